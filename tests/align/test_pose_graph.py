"""A pose graph with a known loop: exact answers, and a contradicting closure rejected."""

from __future__ import annotations

import numpy as np
import pytest

from romap.align import geometry
from romap.align.pose_graph import Edge, optimise

pytest.importorskip("gtsam")

SIGMA = np.array([0.05, 0.05, 0.01])


def _square(n_side: int = 5) -> np.ndarray:
    """Poses around a 4 m square, heading along the path (4 * n_side poses)."""
    poses = []
    for side in range(4):
        heading = side * np.pi / 2
        corner = [(0, 0), (4, 0), (4, 4), (0, 4)][side]
        for k in range(n_side):
            d = 4.0 * k / n_side
            poses.append((corner[0] + d * np.cos(heading), corner[1] + d * np.sin(heading),
                          heading))
    return geometry.compose(np.zeros(3), np.array(poses))


def _chain(truth: np.ndarray, bias: float) -> tuple[np.ndarray, list[Edge]]:
    """Odometry edges with a heading bias per step, and the drifted initial poses."""
    edges, initial = [], [truth[0]]
    for k in range(1, len(truth)):
        step = geometry.relative(truth[k - 1], truth[k])[0] + np.array([0.0, 0.0, bias])
        edges.append(Edge(k - 1, k, step, SIGMA))
        initial.append(geometry.compose(initial[-1], step)[0])
    return np.array(initial), edges


def test_consistent_measurements_give_the_truth_exactly() -> None:
    truth = _square()
    initial, _ = _chain(truth, 0.02)
    edges = [Edge(k - 1, k, geometry.relative(truth[k - 1], truth[k])[0], SIGMA)
             for k in range(1, len(truth))]
    loop = Edge(0, len(truth) - 1, geometry.relative(truth[0], truth[-1])[0], SIGMA, loop=True)
    result = optimise(initial, [*edges, loop])
    np.testing.assert_allclose(result.poses[:, :2], truth[:, :2], atol=1e-6)
    np.testing.assert_allclose(geometry.wrap(result.poses[:, 2] - truth[:, 2]), 0.0, atol=1e-6)
    assert result.kept.tolist() == [True]


def test_a_loop_closure_removes_most_of_the_drift() -> None:
    truth = _square()
    initial, edges = _chain(truth, 0.02)
    loop = Edge(0, len(truth) - 1, geometry.relative(truth[0], truth[-1])[0], SIGMA, loop=True)
    before = np.hypot(*(initial[-1, :2] - truth[-1, :2]))
    result = optimise(initial, [*edges, loop])
    after = np.hypot(*(result.poses[-1, :2] - truth[-1, :2]))
    assert result.kept.tolist() == [True]
    assert after < 0.05 * before


def test_a_contradicting_loop_closure_is_rejected() -> None:
    truth = _square()
    initial, edges = _chain(truth, 0.0)
    good = Edge(0, len(truth) - 1, geometry.relative(truth[0], truth[-1])[0], SIGMA, loop=True)
    wrong_pose = geometry.compose(geometry.relative(truth[0], truth[10])[0],
                                  np.array([1.5, -1.0, 0.4]))[0]
    wrong = Edge(0, 10, wrong_pose, SIGMA, loop=True)
    result = optimise(initial, [*edges, good, wrong])
    assert result.kept.tolist() == [True, False]
    np.testing.assert_allclose(result.poses[:, :2], truth[:, :2], atol=1e-6)
