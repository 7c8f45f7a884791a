"""Command-line options for reading a robot log (CARMEN or ROS bag), shared by the verbs that
take a LOG argument (``romap extract``, ``romap map``), so they mean the same everywhere."""

from __future__ import annotations

import argparse

from romap.io.logs import read_log
from romap.scan_log import ScanLog

LOG_HELP = ("robot log: CARMEN log file (.log, .log.gz, ...) or ROS bag (.bag file, ROS 2 "
            "folder)")


def add_log_options(parser: argparse.ArgumentParser, *, positional: bool = True,
                    trajectory_flag: str = "--trajectory") -> None:
    """Add the LOG argument (unless ``positional`` is False) and the options of
    :func:`read_args_log` to ``parser`` (``trajectory_flag`` names the ROS-bag TUM input
    option, for verbs that write a ``--trajectory`` of their own)."""
    if positional:
        parser.add_argument("log", metavar="LOG", help=LOG_HELP)
    group = parser.add_argument_group("reading the log (CARMEN log or ROS bag)")
    group.add_argument("--lenient", action="store_true",
                       help="CARMEN: skip and count malformed lines instead of stopping")
    group.add_argument("--laser", type=int, default=None,
                       help="CARMEN: laser number (1 front, 2 rear); None: the lowest present")
    group.add_argument("--max-range", type=float, default=None, metavar="METRES",
                       help="CARMEN: readings at or beyond this are no return; None: the log's "
                       "sentinel, at most 80 m")
    group.add_argument("--scan-topic", default=None,
                       help="ROS bag: sensor_msgs/LaserScan topic; None: the only one")
    group.add_argument("--odom-topic", default=None,
                       help="ROS bag: nav_msgs/Odometry topic giving the robot pose")
    group.add_argument("--tf", action="store_true", dest="use_tf",
                       help="ROS bag: take poses from /tf (map/odom -> base -> laser)")
    group.add_argument(trajectory_flag, default=None, metavar="TUM", dest="trajectory",
                       help="ROS bag: robot poses from a TUM trajectory file (t x y z qx qy qz "
                       "qw)")
    group.add_argument("--base-frame", default=None,
                       help="ROS bag: robot base frame; None: odometry's child frame or "
                       "base_link")


def log_options(args: argparse.Namespace) -> dict[str, object]:
    """Reader options set on the command line (unset ones left out, so either format works)."""
    options = {key: getattr(args, key) for key in
               ("lenient", "laser", "max_range", "scan_topic", "odom_topic", "use_tf",
                "trajectory", "base_frame")}
    # ``is``, not ``in``: 0 == False, and --laser 0 / --max-range 0 must reach the reader.
    return {k: v for k, v in options.items() if v is not None and v is not False}


def add_align_option(parser: argparse.ArgumentParser) -> None:
    """Add ``--align``: correct the log's poses with :func:`romap.align.align_log` first."""
    parser.add_argument("--align", action="store_true",
                        help="align the scans first (raw odometry to corrected poses, as "
                        "'romap align'; needs romap[slam])")


def read_args_log(args: argparse.Namespace, path: str | None = None, *,
                  progress: bool = True) -> ScanLog:
    """Read ``path`` (default ``args.log``) with the options added by :func:`add_log_options`."""
    return read_log(path if path is not None else args.log, progress=progress,
                    **log_options(args))
