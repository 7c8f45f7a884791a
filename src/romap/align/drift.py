"""Drifted copies of a log: the ground truth for alignment (``benchmarks/bench_align.py``,
tests). The log's relative motions between scans are integrated again with a translation scale
error, a heading bias per metre travelled and small per-step noise, as wheel odometry drifts."""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from romap.align import geometry
from romap.scan_log import ScanLog


@dataclass(frozen=True)
class DriftParams:
    """How odometry drifts.

    Attributes:
        scale_error: relative error of every translation (0.02: 2% too long).
        heading_bias: heading error per metre travelled, radians (0.5 degree/m by default).
        translation_noise: standard deviation of the per-step translation error, per metre of
            the step (and at least ``translation_noise * 0.1`` m).
        heading_noise: standard deviation of the per-step heading error, radians per metre of
            the step (and at least ``heading_noise * 0.1``).
        seed: random seed of the noise.
    """

    scale_error: float = 0.02
    heading_bias: float = float(np.radians(0.5))
    translation_noise: float = 0.01
    heading_noise: float = float(np.radians(0.2))
    seed: int = 0


def drift_poses(poses: np.ndarray, params: DriftParams | None = None) -> np.ndarray:
    """(S, 3) poses integrated from the relative motions of ``poses`` with drift added; the
    first pose is kept."""
    p = params or DriftParams()
    poses = np.asarray(poses, dtype=float).reshape(-1, 3)
    if len(poses) < 2:
        return poses.copy()
    rng = np.random.default_rng(p.seed)
    steps = geometry.relative(poses[:-1], poses[1:])
    length = np.hypot(steps[:, 0], steps[:, 1])
    scale_t = np.maximum(length, 0.1)
    noisy = steps.copy()
    noisy[:, :2] *= 1.0 + p.scale_error
    noisy[:, :2] += rng.normal(size=(len(steps), 2)) * (p.translation_noise * scale_t)[:, None]
    noisy[:, 2] += p.heading_bias * length + rng.normal(size=len(steps)) * p.heading_noise * scale_t
    out = np.empty_like(poses)
    out[0] = poses[0]
    for k, step in enumerate(noisy, start=1):
        out[k] = geometry.compose(out[k - 1], step)[0]
    return out


def drift_log(log: ScanLog, params: DriftParams | None = None) -> ScanLog:
    """A copy of ``log`` whose robot poses drift (:func:`drift_poses`); laser poses keep their
    mounting on the robot, scans and times are unchanged."""
    robot = drift_poses(log.robot_poses, params)
    mounting = geometry.relative(log.robot_poses, log.laser_poses)
    laser = geometry.compose(robot, mounting)
    return replace(log, robot_poses=robot, laser_poses=laser, odometry=np.zeros((0, 4)),
                   source=f"{log.source} (drifted)")
