"""Files of an aligned log: the CARMEN log (every romap verb reads it) and the TUM trajectory
(one line per scan, the log's own scan timestamps)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from romap.io.carmen_writer import write_carmen
from romap.io.trajectory import write_tum
from romap.scan_log import ScanLog

HOST = "romap-align"


def write_aligned_log(log: ScanLog, path: str | Path) -> str:
    """Write the aligned ``log`` as a CARMEN log (FLASER when the beam layout allows it,
    ROBOTLASER1 otherwise; gzipped for ``.gz``), atomically; returns the message used."""
    header = f"aligned by romap align from {log.source}" if log.source else "aligned by romap"
    return write_carmen(log, path, header=header, host=HOST)


def write_trajectory(log: ScanLog, path: str | Path) -> None:
    """Write the robot pose of every scan as a TUM trajectory ``t x y z qx qy qz qw``."""
    write_tum(path, np.column_stack([log.times, log.robot_poses]))
