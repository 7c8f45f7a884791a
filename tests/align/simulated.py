"""Simulated logs with exact truth for the alignment tests (no pose noise: the log's poses are
the truth)."""

from __future__ import annotations

from functools import cache

import numpy as np

from romap.scan_log import ScanLog
from romap.sim import Scanner, generate_world, simulate_scans


@cache
def clean_log(spacing: float = 0.5) -> ScanLog:
    """A simulated office log whose poses are exact (ranges have 1 cm noise)."""
    world = generate_world("office", seed=3, hallway_length=(14.0, 14.0))
    scanner = Scanner(scan_spacing=spacing, pose_sigma=0.0, heading_sigma_deg=0.0,
                      max_range=30.0)
    return simulate_scans(world, scanner, seed=3).log


def ate(estimate: np.ndarray, truth: np.ndarray) -> float:
    """ATE RMSE (metres) after the best rigid 2-D fit, as evo's APE with ``align=True``."""
    from evo.core import metrics, sync  # noqa: PLC0415
    from evo.core.trajectory import PoseTrajectory3D  # noqa: PLC0415

    def trajectory(poses: np.ndarray) -> PoseTrajectory3D:
        xyz = np.column_stack([poses[:, :2], np.zeros(len(poses))])
        quat = np.column_stack([np.cos(poses[:, 2] / 2), np.zeros((len(poses), 2)),
                                np.sin(poses[:, 2] / 2)])
        return PoseTrajectory3D(xyz, quat, np.arange(len(poses), dtype=float))

    ref, est = sync.associate_trajectories(trajectory(truth), trajectory(estimate))
    est.align(ref)
    ape = metrics.APE(metrics.PoseRelation.translation_part)
    ape.process_data((ref, est))
    return float(ape.get_statistic(metrics.StatisticsType.rmse))
