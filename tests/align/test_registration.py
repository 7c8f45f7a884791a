"""Registration recovers a known rigid motion between two simulated scans."""

from __future__ import annotations

import numpy as np
import pytest

from romap.align import geometry
from romap.align.frontend import scan_points
from romap.align.registration import fitness, prepare, register
from tests.align.simulated import clean_log

pytest.importorskip("small_gicp")


def test_geometry_round_trips() -> None:
    rng = np.random.default_rng(0)
    a, b = rng.normal(size=(5, 3)), rng.normal(size=(5, 3))
    np.testing.assert_allclose(geometry.compose(a, geometry.relative(a, b)),
                               np.column_stack([b[:, :2], geometry.wrap(b[:, 2])]), atol=1e-12)
    for pose in a:
        np.testing.assert_allclose(geometry.from_matrix(geometry.to_matrix(pose)),
                                   [pose[0], pose[1], geometry.wrap(pose[2])], atol=1e-12)


@pytest.mark.parametrize("motion", [(0.3, -0.2, np.radians(5.0)), (-0.5, 0.4, np.radians(-8.0))])
def test_recovers_a_known_motion_of_one_scan(motion: tuple[float, float, float]) -> None:
    log = clean_log()
    points = scan_points(log, 10, 30.0)
    truth = np.array(motion)
    moved = geometry.transform(geometry.inverse(truth)[0], points)  # the scan seen from `truth`
    result = register(prepare(points), prepare(moved), np.zeros(3))
    assert result.fitness > 0.9
    np.testing.assert_allclose(result.pose[:2], truth[:2], atol=0.01)
    assert abs(geometry.wrap(result.pose[2] - truth[2])) < np.radians(0.2)


def test_recovers_the_motion_between_two_simulated_scans() -> None:
    log = clean_log()
    i, j = 20, 21
    truth = geometry.relative(log.laser_poses[i], log.laser_poses[j])[0]
    guess = truth + np.array([0.15, -0.1, np.radians(3.0)])
    result = register(prepare(scan_points(log, i, 30.0)), prepare(scan_points(log, j, 30.0)),
                      guess)
    # Two scans of 1 cm range noise, seen from poses 0.5 m apart: within 3 cm and 0.3 degrees.
    assert np.hypot(*(result.pose[:2] - truth[:2])) < 0.03
    assert abs(geometry.wrap(result.pose[2] - truth[2])) < np.radians(0.3)


def test_too_few_points_give_the_guess_back_with_zero_fitness() -> None:
    guess = np.array([1.0, 2.0, 0.3])
    result = register(prepare(np.zeros((0, 2))), prepare(np.ones((3, 2))), guess)
    assert result.fitness == 0.0
    np.testing.assert_array_equal(result.pose, guess)


def test_fitness_matches_brute_force_nearest_neighbours() -> None:
    # fitness() queries small_gicp's tree of the extruded cloud at its middle layer; a
    # brute-force 2-D nearest neighbour over the downsampled target points is the reference.
    log = clean_log()
    target, source = prepare(scan_points(log, 20, 30.0)), prepare(scan_points(log, 24, 30.0))
    pose = np.array([0.4, -0.1, np.radians(3.0)])
    for inlier_distance in (0.05, 0.1, 0.3):
        share, rmse = fitness(target, source, pose, inlier_distance)
        laid = geometry.transform(pose, source.points)
        d = np.sqrt(((laid[:, None, :] - target.points[None, :, :]) ** 2).sum(-1)).min(axis=1)
        inlier = d <= inlier_distance
        assert share == pytest.approx(inlier.mean(), abs=1e-12)
        assert rmse == pytest.approx(np.sqrt(np.mean(d[inlier] ** 2)), rel=1e-9)
