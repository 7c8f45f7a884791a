"""Bounds every log reader applies, so that memory stays proportional to the data kept.

A :class:`~romap.scan_log.ScanLog` stores scans as (S, B) arrays padded to the widest scan.
:func:`padded_scans` refuses a log whose padding would cost far more than its beams (one wide
scan among many narrow ones), :func:`check_beams` a scan of more than
:data:`romap.limits.MAX_BEAMS` beams, and :func:`check_log_range` poses beyond
:data:`romap.limits.MAX_POSE_COORDINATE` (trajectory resampling would need memory in proportion
to the distance travelled).
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np

from romap.errors import InputError
from romap.limits import MAX_BEAMS, MAX_PADDING_FACTOR, MAX_POSE_COORDINATE
from romap.scan_log import ScanLog

#: Padding below this many cells is always accepted (a few MB).
_PADDING_SLACK = 1_000_000


def check_beams(n_beams: int) -> str | None:
    """Why a scan of ``n_beams`` beams is refused, or None."""
    if n_beams > MAX_BEAMS:
        return f"a scan of {n_beams} beams, more than the {MAX_BEAMS} romap reads"
    return None


def padded_scans(path: str | Path, ranges: Sequence[np.ndarray], angles: Sequence[np.ndarray],
                 ) -> tuple[np.ndarray, np.ndarray]:
    """(S, B) ``ranges`` and ``angles`` padded with NaN to the widest scan; InputError when
    the padded arrays would hold more than :data:`MAX_PADDING_FACTOR` times the beams."""
    widths = np.array([len(r) for r in ranges], dtype=np.int64)
    width = int(widths.max()) if len(widths) else 0
    cells, beams = len(widths) * width, int(widths.sum())
    if cells > MAX_PADDING_FACTOR * beams + _PADDING_SLACK:
        widest = int(widths.argmax())
        msg = (f"scan {widest + 1} has {width} beams but the scans have {beams / len(widths):.0f} "
               f"on average; padding all {len(widths)} scans to it would take "
               f"{16 * cells / 2**30:.1f} GiB (romap pads at most {MAX_PADDING_FACTOR}x)")
        raise InputError(path, msg)
    out_r = np.full((len(widths), width), np.nan)
    out_a = np.full((len(widths), width), np.nan)
    for i, (r, a) in enumerate(zip(ranges, angles, strict=True)):
        out_r[i, : len(r)], out_a[i, : len(a)] = r, a
    return out_r, out_a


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
