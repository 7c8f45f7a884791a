"""Registration information from GICP's Hessian, the odometry noise model, their fusion, and the
chain a loop closure is tested against."""

from __future__ import annotations

import numpy as np
import pytest

from romap.align import geometry
from romap.align.consistency import Chain
from romap.align.odometry import OdometryNoise, fuse
from romap.align.pose_graph import Edge
from romap.align.registration import prepare, register, step_covariance


def _corridor(length: float = 20.0, width: float = 2.0) -> np.ndarray:
    """Two long parallel walls along x: nothing in the scan tells x."""
    x = np.linspace(-length / 2, length / 2, 801)
    return np.concatenate([np.column_stack([x, np.full_like(x, width / 2)]),
                           np.column_stack([x, np.full_like(x, -width / 2)])])


def test_a_corridor_leaves_its_own_axis_undetermined() -> None:
    pytest.importorskip("small_gicp")
    walls = _corridor()
    moved = geometry.transform(geometry.inverse(np.array([0.0, 0.03, 0.01]))[0], walls)
    result = register(prepare(walls), prepare(moved), np.zeros(3))
    covariance = step_covariance(result.information, 0.02)
    assert covariance is not None
    sigmas = np.sqrt(np.diag(covariance))
    # Across the corridor: the requested 2 cm; along it, the ends of the walls are all there is.
    assert sigmas[1] == pytest.approx(0.02, rel=0.05)
    assert sigmas[0] > 5 * sigmas[1]


def test_step_covariance_scales_the_inverse_hessian_exactly() -> None:
    information = np.diag([400.0, 100.0, 1e4])
    covariance = step_covariance(information, 0.05)
    # Best translation: x (information 400, variance 1/400) scaled to 0.05 m.
    expected = np.array([1 / 400, 1 / 100, 1e-4]) * 400 * 0.05 ** 2
    np.testing.assert_allclose(np.diag(covariance), expected)
    assert step_covariance(np.zeros((3, 3)), 0.05) is None


def test_odometry_noise_grows_with_distance_and_turn() -> None:
    noise = OdometryNoise(per_metre=0.1, translation_floor=0.01, heading_per_radian=0.1,
                          heading_per_metre=0.05, heading_floor=0.005)
    sigmas = np.sqrt(np.diag(noise.covariance(np.array([3.0, 4.0, -0.5]))))
    np.testing.assert_allclose(sigmas, [0.51, 0.51, 0.05 + 0.25 + 0.005])


def test_fusion_takes_each_direction_from_the_better_measurement() -> None:
    guess = np.array([1.0, 2.0, 0.3])
    registered = geometry.compose(guess, np.array([0.4, 0.05, 0.02]))[0]
    odometry = np.diag([0.01 ** 2, 0.01 ** 2, 0.01 ** 2])
    registration = np.diag([1.0 ** 2, 0.001 ** 2, 0.001 ** 2])  # sure across, lost along
    pose, covariance = fuse(guess, odometry, registered, registration)
    step = geometry.relative(guess, pose)[0]
    # Along x the odometry wins (1 cm against 1 m); across and in heading the registration.
    expected = np.array([0.4 * 1e-4 / (1e-4 + 1.0), 0.05 * 1e-4 / (1e-4 + 1e-6),
                         0.02 * 1e-4 / (1e-4 + 1e-6)])
    np.testing.assert_allclose(step, expected, rtol=1e-9)
    both = 1 / (1 / np.diag(odometry) + 1 / np.diag(registration))
    np.testing.assert_allclose(np.diag(covariance), both)


def test_an_edge_with_a_covariance_whitens_by_it() -> None:
    covariance = np.array([[4.0, 1.0, 0.0], [1.0, 2.0, 0.0], [0.0, 0.0, 0.01]])
    edge = Edge(0, 1, np.zeros(3), np.ones(3), covariance=covariance)
    error = np.array([0.5, -1.0, 0.2])
    white = edge.whiten(error)
    assert white @ white == pytest.approx(error @ np.linalg.solve(covariance, error), rel=1e-12)


def test_a_chain_accumulates_step_covariances_with_their_lever_arms() -> None:
    a, b = 0.01 ** 2, 0.02 ** 2
    step = np.diag([a, a, b])
    chain = Chain(np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [2.0, 0.0, 0.0]]),
                  np.stack([np.eye(3), step, step]))
    # Node 2 seen from node 0: both steps' noise, and step 1's heading noise swings node 2
    # sideways by 1 m per radian.
    expected = np.array([[2 * a, 0.0, 0.0], [0.0, 2 * a + b, b], [0.0, b, 2 * b]])
    np.testing.assert_allclose(chain.relative_covariance(0, 2), expected, atol=1e-15)
    np.testing.assert_allclose(chain.relative_covariance(1, 2), step, atol=1e-15)
    # A closure matching the chain scores zero; one 10 standard deviations off, 100.
    assert chain.chi2(0, 2, np.array([2.0, 0.0, 0.0]), np.zeros((3, 3))) == pytest.approx(0.0)
    off = np.array([2.0 + 10 * np.sqrt(2 * a), 0.0, 0.0])
    assert chain.chi2(0, 2, off, np.zeros((3, 3))) == pytest.approx(100.0, rel=1e-6)
