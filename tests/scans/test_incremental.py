"""Incremental fusion: the grid kernel against its plain-Python reference (every group a
candidate), and the pair test against the rule it ports."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from romap.scans.extract import ScanLines
from romap.scans.fusion import FusionParams, fuse_groups
from romap.scans.incremental import incremental_groups
from romap.scans.pairs import compatible_xy, tls_line
from tests.scans.reference import reference_groups
from tests.scans.test_fusion import lines_from_points, points_on

P = FusionParams()
TOL = (float(np.cos(P.angle_tolerance)), P.offset_tolerance, P.gap_tolerance,
       P.overlap_offset_tolerance, P.overlap_fraction)


def random_lines(seed: int, n: int, spread: float) -> ScanLines:
    rng = np.random.default_rng(seed)
    pieces = []
    for _ in range(n):
        a = rng.uniform(-spread, spread, 2)
        ang = rng.choice([0.0, np.pi / 2, 0.3, 1.2]) + rng.normal(0, 0.03)
        b = a + rng.uniform(0.05, 6.0) * np.array([np.cos(ang), np.sin(ang)])
        pts = points_on(a, b, int(rng.integers(5, 30))) + rng.normal(0, 0.01, (1, 2))
        pieces.append((pts, int(rng.integers(0, 8))))
    return lines_from_points(pieces)


def same_partition(a, b) -> bool:
    """Whether two group labellings split the lines alike."""
    a, b = np.asarray(a), np.asarray(b)
    pairs = np.unique(np.stack([a, b], axis=1), axis=0)
    return len(pairs) == len(np.unique(a)) == len(np.unique(b))


def grid_and_reference(lines: ScanLines, straight: float) -> tuple[np.ndarray, list[int]]:
    grid = incremental_groups(lines.starts, lines.ends, lines.counts, lines.moments, TOL,
                              angle_tolerance=P.angle_tolerance, straight_tolerance=straight)
    ref = reference_groups(lines.starts, lines.ends, lines.counts, lines.moments, TOL,
                           straight_tolerance=straight)
    return grid, ref


@pytest.mark.parametrize(("seed", "n", "spread"), [(0, 200, 5.0), (1, 300, 10.0),
                                                    (2, 300, 3.0), (3, 150, 30.0)])
@pytest.mark.parametrize("straight", [0.06, np.inf])
def test_grid_equals_reference(seed: int, n: int, spread: float, straight: float) -> None:
    grid, ref = grid_and_reference(random_lines(seed, n, spread), straight)
    np.testing.assert_array_equal(grid, ref)
    assert len(np.unique(grid)) < n  # lines were joined: not a trivial case


@settings(max_examples=25, deadline=None)
@given(st.integers(0, 2**31 - 1), st.integers(2, 120), st.sampled_from([0.5, 2.0, 8.0]))
def test_property_grid_equals_reference(seed: int, n: int, spread: float) -> None:
    grid, ref = grid_and_reference(random_lines(seed, n, spread), P.straight_tolerance)
    np.testing.assert_array_equal(grid, ref)


def test_duplicates_are_one_group() -> None:
    """k copies of one wall cost one representative, not k² pairs: they form one group."""
    wall = points_on((0.0, 0.0), (5.0, 0.0), 50)
    lines = lines_from_points([(wall, k) for k in range(40)])
    grid, ref = grid_and_reference(lines, P.straight_tolerance)
    assert set(grid) == {0} and set(ref) == {0}


@settings(max_examples=60, deadline=None)
@given(st.lists(st.floats(-3, 3), min_size=8, max_size=8))
def test_pair_test_is_symmetric(c: list[float]) -> None:
    assert compatible_xy(*c, *TOL) == compatible_xy(*c[4:], *c[:4], *TOL)


def test_tls_rms_is_the_points_distance_from_their_line() -> None:
    rng = np.random.default_rng(3)
    pts = np.c_[rng.uniform(0, 4, 200), rng.normal(0, 0.03, 200)] @ np.array(
        [[np.cos(0.4), np.sin(0.4)], [-np.sin(0.4), np.cos(0.4)]])
    x, y = pts.T
    mom = np.array([x.sum(), y.sum(), (x * x).sum(), (x * y).sum(), (y * y).sum()])
    cx, cy, dx, dy, rms = tls_line(len(pts), mom)
    centred = pts - pts.mean(axis=0)
    exact = np.sqrt(np.linalg.eigvalsh(centred.T @ centred / len(pts))[0])
    assert rms == pytest.approx(exact, rel=1e-9)
    assert abs(np.dot((-dy, dx), np.linalg.svd(centred)[2][0])) < 1e-9  # normal ⟂ main axis
    assert (cx, cy) == pytest.approx(tuple(pts.mean(axis=0)), rel=1e-12)


def test_order_of_lines_given_does_not_matter() -> None:
    lines = random_lines(7, 300, 6.0)
    perm = np.random.default_rng(1).permutation(len(lines))
    a, assign_a = fuse_groups(lines)
    b, assign_b = fuse_groups(lines.subset(perm))
    assert same_partition(assign_a[perm], assign_b)
    np.testing.assert_allclose(np.sort(a.counts), np.sort(b.counts))
