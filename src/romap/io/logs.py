"""One entry point for robot logs: a ROS bag or a CARMEN log, told apart by what the path is.

ROS 2: a folder (or its ``.db3``/``.mcap`` storage file); ROS 1: a ``.bag`` file or a file
starting with ``#ROSBAG``; anything else is read as a CARMEN log (plain or compressed).
"""

from __future__ import annotations

from pathlib import Path

from romap.errors import InputError
from romap.io.carmen import read_carmen
from romap.io.rosbag import read_rosbag
from romap.io.scan_bounds import check_log_range
from romap.scan_log import ScanLog

_ROS_OPTIONS = ("scan_topic", "odom_topic", "use_tf", "trajectory", "base_frame")
_CARMEN_OPTIONS = ("lenient", "laser", "max_range")


def is_rosbag(path: str | Path) -> bool:
    """Whether ``path`` looks like a ROS 1 or ROS 2 bag (it need not be readable)."""
    path = Path(path)
    if path.is_dir() or path.suffix in (".bag", ".db3", ".mcap"):
        return True
    try:
        with path.open("rb") as handle:
            return handle.read(7) == b"#ROSBAG"
    except OSError:
        return False


def read_log(path: str | Path, *, progress: bool = False, **options: object) -> ScanLog:
    """Read a robot log with :func:`read_rosbag` or :func:`read_carmen`.

    ``options`` are passed on: ``lenient``, ``laser``, ``max_range`` for CARMEN logs;
    ``scan_topic``, ``odom_topic``, ``use_tf``, ``trajectory``, ``base_frame`` for bags. An
    option of the other format that is set (not None/False) is an error.
    """
    ros = is_rosbag(path)
    allowed, other = (_ROS_OPTIONS, "CARMEN") if ros else (_CARMEN_OPTIONS, "ROS bag")
    for key, value in options.items():
        if key not in _ROS_OPTIONS + _CARMEN_OPTIONS:
            raise TypeError(f"read_log() got an unexpected option {key!r}")
        if key not in allowed and value not in (None, False):
            kind = "ROS bag" if ros else "CARMEN log"
            raise InputError(path, f"option {key!r} applies to {other} files, not to this "
                                   f"{kind}")
    given = {k: v for k, v in options.items() if k in allowed}
    if ros:
        log = read_rosbag(path, progress=progress, **given)  # type: ignore[arg-type]
    else:
        log = read_carmen(path, progress=progress, **given)  # type: ignore[arg-type]
    return check_log_range(log)
