"""Accuracy of an alignment against reference poses, in evo's conventions: ATE (absolute
trajectory error: RMSE of positions after the best rigid fit, evo's APE with ``align=True``) and
RPE (relative pose error between consecutive poses). Needs ``evo`` (a dev dependency)."""

from __future__ import annotations

import numpy as np

from romap.errors import RomapError


def _evo() -> tuple[object, object]:
    try:
        from evo.core import metrics, trajectory  # noqa: PLC0415
    except ImportError:
        raise RomapError("alignment accuracy needs the package 'evo': pip install evo") from None
    return metrics, trajectory


def _trajectory(poses: np.ndarray) -> object:
    _, trajectory = _evo()
    poses = np.asarray(poses, dtype=float).reshape(-1, 3)
    xyz = np.column_stack([poses[:, :2], np.zeros(len(poses))])
    quat_wxyz = np.column_stack([np.cos(poses[:, 2] / 2), np.zeros((len(poses), 2)),
                                 np.sin(poses[:, 2] / 2)])
    return trajectory.PoseTrajectory3D(xyz, quat_wxyz, np.arange(len(poses), dtype=float))


def ate_rmse(estimate: np.ndarray, reference: np.ndarray) -> float:
    """ATE RMSE (metres) of (S, 3) planar poses after the best rigid fit onto ``reference``
    (the same scans, in order)."""
    metrics, _ = _evo()
    ref, est = _trajectory(reference), _trajectory(estimate)
    est.align(ref)
    ape = metrics.APE(metrics.PoseRelation.translation_part)
    ape.process_data((ref, est))
    return float(ape.get_statistic(metrics.StatisticsType.rmse))


def rpe_rmse(estimate: np.ndarray, reference: np.ndarray) -> tuple[float, float]:
    """RPE RMSE between consecutive poses: ``(metres, degrees)``."""
    metrics, _ = _evo()
    ref, est = _trajectory(reference), _trajectory(estimate)
    out = []
    relations = (metrics.PoseRelation.translation_part, metrics.PoseRelation.rotation_angle_deg)
    for relation in relations:
        rpe = metrics.RPE(relation, delta=1, delta_unit=metrics.Unit.frames, all_pairs=False)
        rpe.process_data((ref, est))
        out.append(float(rpe.get_statistic(metrics.StatisticsType.rmse)))
    return out[0], out[1]
