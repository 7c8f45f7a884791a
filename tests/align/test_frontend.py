"""Which scans are registered, and how the others follow the odometry between them."""

from __future__ import annotations

import numpy as np

from romap.align import geometry
from romap.align.frontend import TrackingParams, fill_poses, select_nodes


def _odometry(n: int = 40) -> np.ndarray:
    t = np.arange(n) * 0.05
    return np.column_stack([t, 0.2 * np.sin(t), 0.3 * t])


def test_nodes_are_spaced_by_motion_and_include_both_ends() -> None:
    odo = _odometry()
    nodes = select_nodes(odo, TrackingParams(min_motion=0.2, min_turn=10.0))
    assert nodes[0] == 0 and nodes[-1] == len(odo) - 1
    steps = np.hypot(*np.diff(odo[nodes[:-1], :2], axis=0).T)
    assert np.all(steps >= 0.2 - 1e-12) and np.all(steps < 0.2 + 0.06)
    assert select_nodes(np.zeros((5, 3)), TrackingParams()).tolist() == [0, 1, 2, 3, 4]


def test_a_constant_correction_is_applied_exactly_to_every_scan() -> None:
    odo = _odometry()
    nodes = np.array([0, 7, 19, 39])
    correction = np.array([1.0, -2.0, 0.4])
    corrected = geometry.compose(correction, odo)
    filled = fill_poses(odo, nodes, corrected[nodes])
    np.testing.assert_allclose(filled[:, :2], corrected[:, :2], atol=1e-12)
    np.testing.assert_allclose(geometry.wrap(filled[:, 2] - corrected[:, 2]), 0.0, atol=1e-12)


def test_nodes_keep_their_poses_and_scans_between_blend() -> None:
    odo = _odometry()
    nodes = np.array([0, 10, 39])
    poses = odo[nodes] + np.array([[0, 0, 0], [0.1, 0.0, 0.0], [0.3, 0.0, 0.0]])
    filled = fill_poses(odo, nodes, poses)
    np.testing.assert_allclose(filled[nodes], poses, atol=1e-12)
    # Halfway between nodes 0 and 10 the x correction is halfway between 0 and 0.1.
    assert np.isclose(filled[5, 0] - odo[5, 0], 0.05, atol=1e-12)
