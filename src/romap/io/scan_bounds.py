"""Bounds every log reader applies, so that memory stays proportional to the data kept.

A :class:`~romap.scan_log.ScanLog` stores its scans ragged (the beams of all scans end to end),
so a log of one wide scan among many narrow ones costs its beams, no more: :func:`ragged_scans`
joins the per-scan arrays a reader collected. :func:`check_beams` refuses a scan of more than
:data:`romap.limits.MAX_BEAMS` beams, and :func:`check_log_range` poses beyond
:data:`romap.limits.MAX_POSE_COORDINATE` (trajectory resampling would need memory in proportion
to the distance travelled).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from romap.errors import InputError
from romap.limits import MAX_BEAMS, MAX_POSE_COORDINATE
from romap.scan_log import ScanLog


def check_beams(n_beams: int) -> str | None:
    """Why a scan of ``n_beams`` beams is refused, or None."""
    if n_beams > MAX_BEAMS:
        return f"a scan of {n_beams} beams, more than the {MAX_BEAMS} romap reads"
    return None


def ragged_scans(ranges: Sequence[np.ndarray], angles: Sequence[np.ndarray],
                 ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(P,) ``ranges`` and ``angles`` of all scans end to end and their (S + 1,) offsets."""
    widths = np.fromiter((len(r) for r in ranges), dtype=np.int64, count=len(ranges))
    offsets = np.zeros(len(widths) + 1, dtype=np.int64)
    np.cumsum(widths, out=offsets[1:])
    if not len(widths):
        return np.zeros(0), np.zeros(0), offsets
    return (np.concatenate(ranges).astype(float, copy=False),
            np.concatenate(angles).astype(float, copy=False), offsets)


def check_log_range(log: ScanLog) -> ScanLog:
    """``log`` unchanged, or InputError when a pose lies beyond the coordinate limit."""
    for name, poses in (("laser pose", log.laser_poses[:, :2]),
                        ("robot pose", log.robot_poses[:, :2]),
                        ("odometry pose", log.odometry[:, 1:3])):
        with np.errstate(invalid="ignore"):
            far = np.flatnonzero(np.any(np.abs(poses) > MAX_POSE_COORDINATE, axis=1))
        if len(far):
            x, y = poses[far[0]]
            msg = (f"{name} {far[0] + 1} at ({x:.6g}, {y:.6g}) m is beyond the "
                   f"{MAX_POSE_COORDINATE:.0e} m romap reads")
            raise InputError(log.source or None, msg)
    return log
