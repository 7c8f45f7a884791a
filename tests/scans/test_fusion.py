"""Fusion of per-scan lines into one map: recovered walls, exact refits, tolerances."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from romap.scans.extract import ExtractParams, ScanLines, extract_lines
from romap.scans.fusion import FusionParams, fuse_groups, fuse_lines
from romap.segment_map import NO_HALLWAY
from tests.scans.geometry import angle_error, as_rows, best_match, offset_error
from tests.scans.raycast import corridor_walls, scan_log


def lines_from_points(pieces: list[tuple[np.ndarray, int]]) -> ScanLines:
    """ScanLines built directly from point arrays (K, 2) in order, with their scan index."""
    starts, ends, moments = [], [], []
    for pts, _ in pieces:
        centre = pts.mean(axis=0)
        _, _, vt = np.linalg.svd(pts - centre)
        t = (pts[[0, -1]] - centre) @ vt[0]
        starts.append(centre + t[0] * vt[0])
        ends.append(centre + t[1] * vt[0])
        x, y = pts.T
        moments.append([x.sum(), y.sum(), (x * x).sum(), (x * y).sum(), (y * y).sum()])
    return ScanLines(np.array(starts), np.array(ends), np.array([s for _, s in pieces]),
                     np.array([len(p) for p, _ in pieces]), np.array(moments),
                     np.array([p[0] for p, _ in pieces]), np.array([p[-1] for p, _ in pieces]))


def points_on(a, b, n: int) -> np.ndarray:
    t = np.linspace(0.0, 1.0, n)[:, None]
    return np.asarray(a, float) + t * (np.asarray(b, float) - np.asarray(a, float))


@pytest.fixture(scope="module")
def corridor():
    walls = corridor_walls()
    poses = np.stack([np.arange(1.0, 19.5, 0.5), np.zeros(37), np.full(37, 0.05)], axis=1)
    log = scan_log(walls, poses, fov=2 * np.pi, n_beams=720, noise=0.01, seed=7)
    return walls, log, extract_lines(log)


def test_corridor_walls_recovered(corridor) -> None:
    walls, log, lines = corridor
    seg_map = fuse_lines(lines)
    found = as_rows(seg_map.starts, seg_map.ends)
    long_walls = walls[np.hypot(walls[:, 2] - walls[:, 0], walls[:, 3] - walls[:, 1]) > 0.5]
    assert len(long_walls) == 6
    for wall in long_walls:
        k, err = best_match(found, wall)
        assert err < 0.15, (wall, found[k])
        assert angle_error(found[k], wall) < np.deg2rad(0.5)
        assert offset_error(found[k], wall) < 0.02
    assert np.all(seg_map.hallways == NO_HALLWAY)
    assert np.all(seg_map.scan_support >= 2)
    assert np.all(seg_map.scan_support <= len(log))


def test_support_is_the_members_points(corridor) -> None:
    _, _, lines = corridor
    fused, assignment = fuse_groups(lines)
    np.testing.assert_array_equal(fused.counts, np.bincount(assignment, weights=lines.counts))
    assert fused.counts.sum() == lines.counts.sum()


def test_refit_equals_tls_of_all_points() -> None:
    wall = np.array([-4.0, 2.0, 6.0, 2.5])
    poses = [(0.0, 0.0, np.pi / 2), (2.0, 0.3, np.pi / 2 + 0.2), (-1.0, -0.5, 1.3)]
    log = scan_log(wall, poses, noise=0.01, seed=2)
    lines = extract_lines(log, ExtractParams(split_distance=0.1))
    assert len(lines) == 3
    seg_map = fuse_lines(lines, FusionParams(end_support=1))
    assert len(seg_map) == 1
    pts = log.all_points()
    centre = pts.mean(axis=0)
    _, _, vt = np.linalg.svd(pts - centre)
    normal = np.array([-vt[0, 1], vt[0, 0]])
    for end in (seg_map.starts[0], seg_map.ends[0]):
        assert abs((end - centre) @ normal) < 1e-9
    t = (pts - centre) @ vt[0]
    extent = np.sort([(seg_map.starts[0] - centre) @ vt[0], (seg_map.ends[0] - centre) @ vt[0]])
    np.testing.assert_allclose(extent, [t.min(), t.max()], atol=1e-9)
    assert seg_map.support[0] == len(pts)
    assert seg_map.scan_support[0] == 3


@pytest.mark.parametrize(("second", "merged"), [
    (((2.0, 0.0), (5.0, 0.0)), True),    # overlapping, collinear
    (((4.1, 0.0), (6.0, 0.0)), True),    # gap 0.1 < 0.15
    (((4.5, 0.0), (6.0, 0.0)), False),   # gap 0.5: a door opening
    (((2.0, 0.2), (5.0, 0.2)), False),   # parallel, 0.2 m apart
    (((2.0, 0.03), (5.0, 0.03)), True),  # within the offset tolerance
    (((2.0, -1.0), (2.0, 1.0)), False),  # crossing
    (((2.0, 0.0), (5.0, 0.35)), False),  # 6.7 degrees
])
def test_pair_tolerances(second, merged: bool) -> None:
    first = points_on((0.0, 0.0), (4.0, 0.0), 40)
    other = points_on(*second, 30)
    nudged = first + np.array([0.0, 0.001])
    lines = lines_from_points([(first, 0), (nudged, 1), (other, 2), (other, 3)])
    _, assignment = fuse_groups(lines, FusionParams(passes=1))
    assert (assignment[0] == assignment[2]) == merged
    assert assignment[0] == assignment[1]


def test_single_scan_segments_dropped() -> None:
    a = points_on((0.0, 0.0), (4.0, 0.0), 40)
    b = points_on((0.0, 3.0), (4.0, 3.0), 40)
    lines = lines_from_points([(a, 0), (a, 1), (b, 2)])
    assert len(fuse_lines(lines)) == 1
    assert len(fuse_lines(lines, FusionParams(min_scans=1))) == 2


def test_result_does_not_depend_on_line_order(corridor) -> None:
    _, _, lines = corridor
    perm = np.random.default_rng(0).permutation(len(lines))
    a = fuse_lines(lines)
    b = fuse_lines(lines.subset(perm))
    assert len(a) == len(b)
    key_a = np.sort(np.round(np.hstack([a.starts, a.ends, a.support[:, None]]), 6), axis=0)
    key_b = np.sort(np.round(np.hstack([b.starts, b.ends, b.support[:, None]]), 6), axis=0)
    np.testing.assert_allclose(key_a, key_b, atol=1e-6)


def test_empty_input() -> None:
    empty = lines_from_points([(points_on((0, 0), (1, 0), 5), 0)]).subset(np.zeros(0, int))
    assert len(fuse_lines(empty)) == 0


def test_one_overlong_scan_line_does_not_stretch_the_end() -> None:
    wall = [points_on((0.0, 0.0), (4.0, 0.0), 40) for _ in range(6)]
    stretched = points_on((0.0, 0.0), (4.8, 0.0), 48)  # one misaligned scan runs on 0.8 m
    lines = lines_from_points([(w, s) for s, w in enumerate(wall)] + [(stretched, 9)])
    fused = fuse_lines(lines)
    assert len(fused) == 1
    np.testing.assert_allclose(np.sort([fused.starts[0, 0], fused.ends[0, 0]]), [0.0, 4.0],
                               atol=1e-9)
    full = fuse_lines(lines, FusionParams(end_support=1))
    np.testing.assert_allclose(np.sort([full.starts[0, 0], full.ends[0, 0]]), [0.0, 4.8],
                               atol=1e-9)
    # A segment of few scan lines (fewer than end_support_lines) keeps every line's extent.
    few = lines_from_points([(w, s) for s, w in enumerate(wall[:3])] + [(stretched, 9)])
    fused = fuse_lines(few)
    np.testing.assert_allclose(np.sort([fused.starts[0, 0], fused.ends[0, 0]]), [0.0, 4.8],
                               atol=1e-9)


@settings(max_examples=30, deadline=None)
@given(st.integers(0, 2**31 - 1), st.integers(1, 40))
def test_random_lines_fuse_consistently(seed: int, n: int) -> None:
    rng = np.random.default_rng(seed)
    pieces = []
    for _ in range(n):
        a = rng.uniform(-5, 5, 2)
        # Many near a few shared directions, so that merges happen.
        ang = rng.choice([0.0, np.pi / 2, 0.3]) + rng.normal(0, 0.02)
        b = a + rng.uniform(0.2, 4.0) * np.array([np.cos(ang), np.sin(ang)])
        pts = points_on(a, b, int(rng.integers(10, 40))) + rng.normal(0, 0.005, (1, 2))
        pieces.append((pts, int(rng.integers(0, 5))))
    lines = lines_from_points(pieces)
    fused, assignment = fuse_groups(lines)
    assert fused.counts.sum() == lines.counts.sum()
    assert np.all(np.isfinite(fused.starts)) and np.all(np.isfinite(fused.ends))
    raw = np.concatenate([lines.first, lines.last])
    lo, hi = raw.min(axis=0) - 0.2, raw.max(axis=0) + 0.2
    assert np.all((fused.starts >= lo) & (fused.starts <= hi))
    assert np.all((fused.ends >= lo) & (fused.ends <= hi))
    assert assignment.min() >= 0 and assignment.max() < len(fused)
