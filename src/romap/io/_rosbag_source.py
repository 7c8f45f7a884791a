"""Access to ROS bags through the optional ``rosbags`` library: opening, topic choice, and the
conversion of LaserScan, Odometry and tf messages to numbers. ``rosbags`` is imported lazily."""

from __future__ import annotations

import sys
from collections.abc import Iterator
from contextlib import contextmanager, suppress
from pathlib import Path
from typing import Any

import numpy as np
from tqdm import tqdm

from romap.errors import InputError, RomapError
from romap.io._planar_tf import wrap
from romap.io.scan_bounds import check_beams
from romap.io.trajectory import quaternion_yaw
from romap.limits import MAX_RANGE

LASERSCAN = "sensor_msgs/msg/LaserScan"
ODOMETRY = "nav_msgs/msg/Odometry"
TF_TYPES = frozenset({"tf2_msgs/msg/TFMessage", "tf/msg/tfMessage"})
_MISSING = "reading ROS bags needs the optional package 'rosbags': pip install 'romap[ros]'"


def _rosbags() -> Any:
    """The ``rosbags`` modules used here, or a RomapError telling how to install them."""
    try:
        from rosbags import highlevel, typesys  # noqa: PLC0415 (optional extra)
    except ImportError:
        raise RomapError(_MISSING) from None
    return highlevel, typesys


#: What a damaged bag can make rosbags and its storage back ends (sqlite via apsw, mcap,
#: struct unpacking, yaml) raise is open-ended, so any exception from inside the library
#: becomes an InputError naming its type.
_LIBRARY_ERRORS = (Exception,)


def _describe(err: Exception) -> str:
    return f"cannot read ROS bag: {type(err).__name__}: {err}"


def _bag_path(path: Path) -> Path:
    """ROS 2: a storage file inside a bag folder stands for the folder."""
    if path.is_file() and path.suffix in (".db3", ".mcap") and (
            path.parent / "metadata.yaml").is_file():
        return path.parent
    return path


@contextmanager
def open_bag(path: Path) -> Iterator[Any]:
    """An open ``rosbags`` AnyReader; library errors become InputError."""
    highlevel, typesys = _rosbags()
    if not path.exists():
        raise InputError(path, "no such file or folder")
    bag = _bag_path(path)
    if bag.is_dir() and not (bag / "metadata.yaml").is_file():
        raise InputError(path, "folder without metadata.yaml, expected a ROS 2 bag")
    if bag.is_file() and bag.suffix != ".bag":
        with suppress(OSError), bag.open("rb") as handle:
            if handle.read(7) == b"#ROSBAG":
                raise InputError(path, "a ROS 1 bag must be named *.bag (rosbags tells ROS 1 "
                                       "from ROS 2 by the suffix)")
    try:
        store = typesys.get_typestore(typesys.Stores.ROS2_HUMBLE)
        reader = highlevel.AnyReader([bag], default_typestore=store)
        reader.open()
    except _LIBRARY_ERRORS as err:
        raise InputError(path, _describe(err)) from None
    try:
        yield reader
    except RomapError:
        raise
    except _LIBRARY_ERRORS as err:  # e.g. a metadata.yaml value rosbags parses lazily
        raise InputError(path, _describe(err)) from None
    finally:
        reader.close()


def choose_scan_topic(path: Path, topics: dict[str, str], wanted: str | None) -> str:
    """The LaserScan topic to read (``wanted`` or the only one), else an error listing them."""
    scans = sorted(t for t, typ in topics.items() if typ == LASERSCAN)
    if wanted is not None:
        if topics.get(wanted) == LASERSCAN:
            return wanted
        what = "is not a LaserScan topic" if wanted in topics else "is not in the bag"
        raise InputError(path, f"topic {wanted!r} {what}; LaserScan topics: "
                               f"{', '.join(scans) or 'none'}")
    if len(scans) == 1:
        return scans[0]
    if not scans:
        listed = ", ".join(f"{t} ({typ})" for t, typ in sorted(topics.items())) or "none"
        raise InputError(path, f"no sensor_msgs/LaserScan topic; topics: {listed}")
    raise InputError(path, f"{len(scans)} LaserScan topics ({', '.join(scans)}): "
                           "choose one with scan_topic (--scan-topic)")


def messages(path: Path, reader: Any, topics: list[str],
             progress: bool) -> Iterator[tuple[str, float, Any]]:
    """``(topic, bag time in seconds, deserialized message)`` of ``topics``, in time order."""
    conns = [c for c in reader.connections if c.topic in topics]
    total = sum(c.msgcount for c in conns)
    with tqdm(total=total, unit="msg", file=sys.stderr, desc=path.name, leave=False,
              disable=not progress) as bar:
        try:
            for conn, stamp, raw in reader.messages(connections=conns):
                bar.update(1)
                yield conn.topic, stamp * 1e-9, reader.deserialize(raw, conn.msgtype)
        except InputError:
            raise
        except _LIBRARY_ERRORS as err:
            raise InputError(path, _describe(err)) from None


def _time(header: Any, fallback: float) -> float:
    t = float(header.stamp.sec) + 1e-9 * float(header.stamp.nanosec)
    return t if t > 0 else fallback


def _frame(name: str) -> str:
    return name.lstrip("/")


def scan_arrays(msg: Any, stamp: float) -> tuple[float, str, np.ndarray, np.ndarray, float]:
    """``(time, frame, ranges, angles, range_max)`` of a LaserScan; no return -> NaN.

    No return: not finite, below ``range_min`` or at/above ``range_max`` (REP 117).
    """
    too_many = check_beams(len(msg.ranges))
    if too_many is not None:
        raise ValueError(too_many)
    ranges = np.array(msg.ranges, dtype=float)
    angles = float(msg.angle_min) + float(msg.angle_increment) * np.arange(len(ranges))
    ranges[~np.isfinite(angles)] = np.nan  # a NaN angle_increment: no usable beam
    lo, hi = float(msg.range_min), float(msg.range_max)
    with np.errstate(invalid="ignore"):
        bad = ~np.isfinite(ranges) | (ranges < max(lo, 0.0)) | (ranges <= 0)
        if np.isfinite(hi) and hi > 0:
            bad |= ranges >= hi
        bad |= ranges > MAX_RANGE
    ranges[bad] = np.nan
    return _time(msg.header, stamp), _frame(msg.header.frame_id), ranges, angles, hi


def _planar(position: Any, rotation: Any) -> tuple[float, float, float]:
    yaw = quaternion_yaw(rotation.x, rotation.y, rotation.z, rotation.w)
    return float(position.x), float(position.y), float(wrap(yaw))


def odometry_pose(msg: Any, stamp: float) -> tuple[float, str, str, tuple[float, float, float]]:
    """``(time, frame, child frame, (x, y, yaw))`` of a nav_msgs/Odometry message."""
    pose = _planar(msg.pose.pose.position, msg.pose.pose.orientation)
    return _time(msg.header, stamp), _frame(msg.header.frame_id), _frame(msg.child_frame_id), pose


def transforms(msg: Any, stamp: float) -> Iterator[tuple[str, str, float,
                                                         tuple[float, float, float]]]:
    """``(parent, child, time, (x, y, yaw))`` of each transform of a tf message."""
    for tf in msg.transforms:
        pose = _planar(tf.transform.translation, tf.transform.rotation)
        yield _frame(tf.header.frame_id), _frame(tf.child_frame_id), _time(tf.header, stamp), pose
