"""Ray casting against exact distances, and the noise model of simulated scans."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from romap.errors import RomapError
from romap.labels import Label
from romap.sim import NO_HIT, Scanner, cast_rays, simulate_scans
from romap.sim.laser import scan_poses
from romap.sim.truth import point_segment_distance
from romap.sim.world import Wall, World


def _world(*lines: tuple[tuple[float, float], tuple[float, float]]) -> World:
    walls = [Wall(f"w{k}", np.array(line, float), Label.WALL) for k, line in enumerate(lines)]
    traj = np.array([[0.0, 0.0, 0.0, 0.0], [10.0, 5.0, 0.0, 0.0]])
    return World(walls=walls, trajectory=traj)


def _rays(angles: np.ndarray) -> np.ndarray:
    return np.stack([np.cos(angles), np.sin(angles)], axis=1)


def test_distances_to_a_wall_are_exact() -> None:
    surf = _world(((-50.0, 1.0), (50.0, 1.0))).surfaces()
    a = np.deg2rad(np.arange(5.0, 176.0, 5.0))
    dist, index, cos_inc = cast_rays(np.zeros((len(a), 2)), _rays(a), surf)
    np.testing.assert_allclose(dist, 1.0 / np.sin(a), rtol=1e-12)
    np.testing.assert_allclose(cos_inc, np.sin(a), rtol=1e-12)
    assert np.all(index == 0)
    back, idx, _ = cast_rays(np.zeros((3, 2)), _rays(np.array([-0.5, 0.0, np.pi])), surf)
    assert np.all(np.isnan(back)) and np.all(idx == NO_HIT)  # behind or parallel: no hit


def test_nearest_of_several_surfaces_and_max_range() -> None:
    # a 4 x 2 box around (0, 0) plus a pillar in front of the right wall
    box = _world(((-2, -1), (2, -1)), ((2, -1), (2, 1)), ((2, 1), (-2, 1)),
                 ((-2, 1), (-2, -1)), ((1.0, -0.2), (1.0, 0.2)))
    surf = box.surfaces()
    dist, index, _ = cast_rays(np.zeros((4, 2)), _rays(np.array([0.0, np.pi / 2, np.pi,
                                                                  -np.pi / 2])), surf)
    np.testing.assert_allclose(dist, [1.0, 1.0, 2.0, 1.0])
    assert list(index) == [4, 2, 3, 0]
    corner = np.arctan2(1.0, 2.0)
    d, k, _ = cast_rays(np.zeros((1, 2)), _rays(np.array([corner + 1e-6])), surf)
    assert k[0] == 2 and d[0] == pytest.approx(np.sqrt(5.0), rel=1e-5)
    far, kf, _ = cast_rays(np.zeros((1, 2)), _rays(np.array([np.pi])), surf, max_range=1.5)
    assert np.isnan(far[0]) and kf[0] == NO_HIT


@settings(max_examples=60, deadline=None)
@given(st.lists(st.integers(-500, 500), min_size=6, max_size=6),
       st.floats(-np.pi, np.pi, allow_nan=False))
def test_a_hit_lies_on_the_surface_and_a_miss_is_a_true_miss(ints: list[int], a: float) -> None:
    xs = np.array(ints, float) / 100.0
    p, q, o = xs[:2], xs[2:4], xs[4:6]
    if np.hypot(*(q - p)) < 1e-3:
        return
    surf = _world((tuple(p), tuple(q))).surfaces()
    d = np.array([np.cos(a), np.sin(a)])
    dist, _, _ = cast_rays(o[None], d[None], surf)
    if np.isfinite(dist[0]):
        hit = o + dist[0] * d
        gap, _ = point_segment_distance(hit[None], p[None], q[None])
        assert gap[0] < 1e-7 * (1 + dist[0])
    else:
        side_p = d[0] * (p - o)[1] - d[1] * (p - o)[0]
        side_q = d[0] * (q - o)[1] - d[1] * (q - o)[0]
        if min(abs(side_p), abs(side_q)) < 1e-9:
            return  # an endpoint on the ray's line: touching, either answer is right
        # the segment's line crosses the ray's line behind the origin, or not within the segment
        if side_p * side_q < 0:
            crossing = p + side_p / (side_p - side_q) * (q - p)
            assert (crossing - o) @ d <= 1e-9


def test_scanner_layout() -> None:
    np.testing.assert_allclose(np.diff(Scanner(beams=181).angles), np.deg2rad(1.0))
    assert Scanner(beams=361).angles[0] == pytest.approx(-np.pi / 2)
    assert Scanner(beams=361).angles[-1] == pytest.approx(np.pi / 2)
    full = Scanner(beams=360, fov_deg=360).angles
    assert full[-1] < np.pi - 1e-9 and np.diff(full).min() > 0
    with pytest.raises(RomapError, match="scanner: dropout must be in"):
        Scanner(dropout=1.5)


def test_noise_free_scans_match_exact_ranges() -> None:
    world = _world(((-500.0, 1.0), (500.0, 1.0)), ((-500.0, -1.5), (500.0, -1.5)))
    sc = Scanner(beams=181, range_sigma=0, dropout=0, pose_sigma=0, heading_sigma_deg=0,
                 max_range=200, max_incidence_deg=90, scan_spacing=1.0)
    sim = simulate_scans(world, sc, seed=0)
    assert len(sim.log) == 6
    a = sc.angles
    expected = np.where(a > 0, 1.0 / np.sin(np.where(a > 0, a, 1)),
                        1.5 / np.sin(np.where(a < 0, -a, 1)))
    expected[np.abs(a) < 1e-12] = np.nan  # along the walls: no return
    np.testing.assert_allclose(sim.log.padded()[0], np.tile(expected, (6, 1)), rtol=1e-9)
    assert np.all(sim.hits[:, a > 0] == 0) and np.all(sim.hits[:, a < 0] == 1)
    np.testing.assert_array_equal(sim.log.laser_poses, sim.true_poses)
    np.testing.assert_allclose(sim.log.points(2)[:, 1].max(), 1.0)


def test_noise_dropout_and_pose_error_have_their_sizes() -> None:
    world = _world(((-50.0, 1.0), (50.0, 1.0)), ((-50.0, -1.0), (50.0, -1.0)))
    world.trajectory = np.array([[0.0, 0.0, 0.0, 0.0], [100.0, 40.0, 0.0, 0.0]])
    sc = Scanner(beams=181, range_sigma=0.02, dropout=0.05, max_incidence_deg=80,
                 pose_sigma=0.03, heading_sigma_deg=0.5, pose_correlation=1.0, scan_spacing=0.5)
    sim = simulate_scans(world, sc, seed=1)
    a = np.abs(sc.angles)
    grazing = a <= np.deg2rad(10.5)  # incidence above 80 degrees on walls along the axis
    lost = np.isnan(sim.log.padded()[0])[:, ~grazing]
    assert lost.mean() == pytest.approx(0.05, abs=0.01)
    assert np.all(np.isnan(sim.log.padded()[0][:, a < np.deg2rad(9.5)]))
    with np.errstate(divide="ignore"):
        exact = 1.0 / np.abs(np.sin(sc.angles))
    err = (sim.log.padded()[0] - exact[None])[:, ~grazing]
    assert np.nanstd(err) == pytest.approx(0.02, rel=0.1)
    pose_err = sim.log.laser_poses - sim.true_poses
    assert np.std(pose_err[:, :2]) == pytest.approx(0.03, rel=0.3)
    assert np.std(pose_err[:, 2]) == pytest.approx(np.deg2rad(0.5), rel=0.3)
    again = simulate_scans(world, sc, seed=1).log
    assert again.beam_ranges.tobytes() == sim.log.beam_ranges.tobytes()


def test_scan_poses_follow_the_trajectory() -> None:
    world = _world(((0, 1), (1, 1)))
    world.trajectory = np.array([[0.0, 0.0, 0.0, 0.0], [2.0, 1.0, 0.0, 0.0],
                                 [4.0, 1.0, 1.0, np.pi / 2]])
    poses = scan_poses(world, 0.5)
    np.testing.assert_allclose(poses[:, 1:3], [[0, 0], [0.5, 0], [1, 0], [1, 0.5], [1, 1]])
    with pytest.raises(RomapError, match="no trajectory"):
        scan_poses(World(), 0.5)


@pytest.mark.parametrize(("kwargs", "message"), [
    ({"scan_spacing": 1e-9}, "scanner: scan_spacing must be at least 0.01 m, got 1e-09"),
    ({"scan_spacing": float("inf")}, "scanner: scan_spacing must be a finite number, got inf"),
    ({"max_range": float("inf")}, "scanner: max_range must be a finite number"),
    ({"range_sigma": float("nan")}, "scanner: range_sigma must be a finite number"),
    ({"beams": 10**6}, "scanner: beams must be a whole number from 2 to 3600"),
    ({"beams": 2.5}, "scanner: beams must be a whole number"),
    ({"pose_correlation": float("inf")}, "pose_correlation must be a finite number"),
])
def test_scanner_refuses_values_that_cannot_finish(kwargs: dict, message: str) -> None:
    with pytest.raises(RomapError) as info:
        Scanner(**kwargs)
    assert message in str(info.value)


def test_a_trajectory_needing_too_many_scans_is_refused_before_casting() -> None:
    from romap.sim.laser import MAX_SCANS  # noqa: PLC0415

    traj = np.array([[0.0, 0.0, 0.0, 0.0], [1.0, 0.011 * MAX_SCANS, 0.0, 0.0]])
    world = World(walls=[Wall("w", np.array([[0.0, 1.0], [1.0, 1.0]]))], trajectory=traj)
    with pytest.raises(RomapError, match=r"more than 50000; use a shorter trajectory"):
        scan_poses(world, 0.01)
    assert len(scan_poses(world, 0.02)) == int(0.011 * MAX_SCANS / 0.02) + 1
