"""ScanLog construction, including the empty log."""

from __future__ import annotations

import numpy as np

from romap.scan_log import ScanLog


def test_empty_scan_log_can_be_built() -> None:
    log = ScanLog(times=[], laser_poses=np.zeros((0, 3)), robot_poses=np.zeros((0, 3)),
                  ranges=np.zeros((0, 181)), angles=np.zeros((0, 181)), max_ranges=[])
    assert len(log) == 0
    assert log.ranges.shape == (0, 181)
    assert log.all_points().shape == (0, 2)


def test_points_skip_no_returns() -> None:
    log = ScanLog(times=[0.0], laser_poses=[[1.0, 2.0, np.pi / 2]], robot_poses=[[1.0, 2.0, 0.0]],
                  ranges=[[1.0, np.nan, 2.0]], angles=[[0.0, 0.1, -np.pi / 2]], max_ranges=[80.0])
    np.testing.assert_allclose(log.points(0), [[1.0, 3.0], [3.0, 2.0]], atol=1e-12)
    np.testing.assert_allclose(log.all_points(), log.points(0))
