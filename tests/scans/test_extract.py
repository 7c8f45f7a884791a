"""Per-scan line extraction against ray-cast scans of known walls."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from romap.scan_log import ScanLog
from romap.scans.extract import ExtractParams, extract_lines, extract_scan
from tests.scans.geometry import angle_error, as_rows, best_match, endpoint_error, offset_error
from tests.scans.raycast import cast, scan_log

#: Tolerances for noise-free scans: angle (rad), offset (m), end points (m, about one beam
#: spacing at grazing incidence).
ANGLE_TOL = np.deg2rad(0.2)
OFFSET_TOL = 0.005
END_TOL = 0.15


def rows(lines) -> np.ndarray:
    return as_rows(lines.starts, lines.ends)


def test_single_straight_wall_gives_one_line() -> None:
    wall = np.array([-5.0, 2.0, 5.0, 2.0])
    log = scan_log(wall, [(0.0, 0.0, np.pi / 2)])
    lines = extract_lines(log)
    assert len(lines) == 1
    seg = rows(lines)[0]
    assert angle_error(seg, wall) < ANGLE_TOL
    assert offset_error(seg, wall) < OFFSET_TOL
    assert endpoint_error(seg, wall) < END_TOL
    assert lines.counts[0] == np.isfinite(log.padded()[0][0]).sum()
    assert lines.scans[0] == 0


def test_room_walls_recovered_from_noisy_scan() -> None:
    room = np.array([[0, 0, 6, 0], [6, 0, 6, 4], [6, 4, 0, 4], [0, 4, 0, 0]], float)
    log = scan_log(room, [(3.0, 2.0, 0.3)], fov=2 * np.pi, n_beams=720, noise=0.005, seed=3)
    found = rows(extract_lines(log))
    assert len(found) == 4
    for wall in room:
        k, err = best_match(found, wall)
        assert err < END_TOL
        assert angle_error(found[k], wall) < np.deg2rad(0.5)
        assert offset_error(found[k], wall) < 0.02


def test_moments_are_sums_over_support_points() -> None:
    wall = np.array([-5.0, 2.0, 5.0, 2.0])
    log = scan_log(wall, [(0.5, -0.2, np.pi / 2 + 0.1)], noise=0.01, seed=1)
    lines = extract_lines(log, ExtractParams(split_distance=0.1))
    assert len(lines) == 1
    pts = log.points(0)
    expected = [pts[:, 0].sum(), pts[:, 1].sum(), (pts[:, 0] ** 2).sum(),
                (pts[:, 0] * pts[:, 1]).sum(), (pts[:, 1] ** 2).sum()]
    np.testing.assert_allclose(lines.moments[0], expected, rtol=1e-12)
    # End points are the first and last point projected on the TLS line (numpy reference).
    centre = pts.mean(axis=0)
    _, _, vt = np.linalg.svd(pts - centre)
    direction = vt[0]
    t = (pts[[0, -1]] - centre) @ direction
    np.testing.assert_allclose(
        np.sort(np.stack([lines.starts[0], lines.ends[0]]), axis=0),
        np.sort(centre + t[:, None] * direction, axis=0), atol=1e-9)


def test_wrap_around_joins_wall_across_beam_zero() -> None:
    # Beam 0 of a 360-degree scan points at -180 degrees, into the middle of the wall x = -2.
    walls = np.array([[-2.0, -3.0, -2.0, 3.0], [3.0, -3.0, 3.0, 3.0]])
    log = scan_log(walls, [(0.0, 0.0, 0.0)], fov=2 * np.pi, n_beams=720)
    found = rows(extract_lines(log))
    assert len(found) == 2
    for wall in walls:
        _, err = best_match(found, wall)
        assert err < END_TOL


def test_wrap_around_closed_room_is_not_cut_at_beam_zero() -> None:
    room = np.array([[-2, -1.5, 4, -1.5], [4, -1.5, 4, 2], [4, 2, -2, 2], [-2, 2, -2, -1.5]])
    log = scan_log(room, [(0.0, 0.0, 0.0)], fov=2 * np.pi, n_beams=720)
    found = rows(extract_lines(log))
    assert len(found) == 4
    for wall in room:
        _, err = best_match(found, wall)
        assert err < END_TOL


def test_partial_scan_is_not_wrapped() -> None:
    # A 340-degree scan: the first and last points lie 0.1 m apart on one wall behind the laser,
    # but the beams between them are missing, so the wall must come out as two lines.
    wall = np.array([-0.3, -3.0, -0.3, 3.0])
    log = scan_log(wall, [(0.0, 0.0, 0.0)], fov=np.deg2rad(340.0), n_beams=681)
    found = rows(extract_lines(log))
    assert len(found) == 2
    for seg in found:
        assert offset_error(seg, wall) < OFFSET_TOL


def test_no_return_beams_break_a_line() -> None:
    wall = np.array([-5.0, 2.0, 5.0, 2.0])
    log = scan_log(wall, [(0.0, 0.0, np.pi / 2)])
    log.beam_ranges[180] = np.nan  # scan 0, straight ahead, x = 0
    found = rows(extract_lines(log))
    assert len(found) == 2
    for seg in found:
        assert angle_error(seg, wall) < ANGLE_TOL
        assert offset_error(seg, wall) < OFFSET_TOL
    assert np.all(np.abs(found[:, [0, 2]]).min(axis=1) < 0.05)  # both end near x = 0


def test_all_nan_and_very_few_points_give_no_lines() -> None:
    angles = np.linspace(-np.pi / 2, np.pi / 2, 181)
    assert len(extract_scan(np.full(181, np.nan), angles)) == 0
    few = np.full(181, np.nan)
    few[90:93] = 2.0
    assert len(extract_scan(few, angles)) == 0
    assert len(extract_scan([2.0, 2.0], [0.0, 0.01])) == 0
    assert len(extract_scan(np.zeros(0), np.zeros(0))) == 0


def test_minimum_points_and_length_respected() -> None:
    wall = np.array([-5.0, 2.0, 5.0, 2.0])
    log = scan_log(wall, [(0.0, 0.0, np.pi / 2)])
    n = int(np.isfinite(log.padded()[0]).sum())
    assert len(extract_lines(log, ExtractParams(min_points=n))) == 1
    assert len(extract_lines(log, ExtractParams(min_points=n + 1))) == 0
    assert len(extract_lines(log, ExtractParams(min_length=11.0))) == 0


def test_range_gap_splits_collinear_walls() -> None:
    walls = np.array([[-5.0, 2.0, -0.5, 2.0], [0.5, 2.0, 5.0, 2.0], [-3, 6, 3, 6]])
    log = scan_log(walls, [(0.0, 0.0, np.pi / 2)])
    found = rows(extract_lines(log))
    for wall in walls[:2]:
        _, err = best_match(found, wall)
        assert err < END_TOL


def test_scan_without_beams() -> None:
    log = ScanLog.from_rows(times=np.zeros(1), laser_poses=np.zeros((1, 3)),
                            robot_poses=np.zeros((1, 3)), ranges=np.zeros((1, 0)),
                            angles=np.zeros((1, 0)), max_ranges=np.ones(1))
    assert len(extract_lines(log)) == 0


@settings(max_examples=25, deadline=None)
@given(angle=st.floats(-np.pi, np.pi), offset=st.floats(1.0, 6.0),
       shift=st.floats(-1.0, 1.0), length=st.floats(3.0, 8.0))
def test_random_wall_recovered(angle: float, offset: float, shift: float,
                               length: float) -> None:
    normal = np.array([np.cos(angle), np.sin(angle)])
    along = np.array([-normal[1], normal[0]])
    centre = offset * normal + shift * along
    wall = np.concatenate([centre - 0.5 * length * along, centre + 0.5 * length * along])
    ranges = cast(wall, (0.0, 0.0, 0.0), np.linspace(-np.pi, np.pi, 720, endpoint=False))
    lines = extract_scan(ranges, np.linspace(-np.pi, np.pi, 720, endpoint=False))
    assert len(lines) == 1
    seg = rows(lines)[0]
    assert angle_error(seg, wall) < ANGLE_TOL
    assert offset_error(seg, wall) < OFFSET_TOL
    assert endpoint_error(seg, wall) < 0.25


@pytest.mark.parametrize("heading", [0.0, 1.0, -2.5])
def test_world_frame_follows_pose(heading: float) -> None:
    wall = np.array([1.0, 3.0, 7.0, 3.0])
    pose = (4.0, 0.5, heading)
    log = scan_log(wall, [pose], fov=2 * np.pi, n_beams=720)
    found = rows(extract_lines(log))
    assert len(found) == 1
    assert endpoint_error(found[0], wall) < END_TOL


@pytest.mark.parametrize(("step_deg", "n_hit", "found"), [(1.0, 5, 1), (1.0, 3, 0),
                                                          (0.5, 7, 0), (0.5, 8, 1)])
def test_min_points_scale_with_beam_spacing(step_deg: float, n_hit: int, found: int) -> None:
    # ExtractParams.min_points = 8 at 0.5 degree spacing: 4 at 1 degree.
    angles = np.deg2rad(-90.0 + step_deg * np.arange(int(180 / step_deg) + 1))
    ranges = np.full(len(angles), np.nan)
    mid = len(angles) // 2
    hit = slice(mid, mid + n_hit)
    ranges[hit] = 3.0 / np.cos(angles[hit])  # points on the line x = 3
    lines = extract_scan(ranges, angles, params=ExtractParams(min_length=0.0))
    assert len(lines) == found


@settings(max_examples=40, deadline=None)
@given(st.lists(st.one_of(st.floats(-1.0, 40.0), st.just(np.nan), st.just(np.inf)),
                min_size=0, max_size=400),
       st.sampled_from([np.pi, 2 * np.pi, np.deg2rad(270.0)]))
def test_arbitrary_ranges_give_finite_lines(values, fov: float) -> None:
    ranges = np.array(values, dtype=float)
    n = len(ranges)
    angles = -0.5 * fov + fov * np.arange(n) / max(n, 1)
    lines = extract_scan(ranges, angles, pose=(1.0, -2.0, 0.3))
    assert np.all(np.isfinite(lines.starts)) and np.all(np.isfinite(lines.ends))
    assert np.all(lines.lengths >= ExtractParams().min_length - 1e-9)
    assert lines.counts.sum() <= np.isfinite(ranges).sum() + len(lines)  # corners shared
