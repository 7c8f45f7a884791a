"""Reader of ROS 1 and ROS 2 bags (``sensor_msgs/LaserScan``) into a ScanLog, via ``rosbags``.

Optional extra: ``pip install 'romap[ros]'``; no ROS install needed. Poses come from one of:
a ``nav_msgs/Odometry`` topic, the tf tree (``/tf``, ``/tf_static``: world -> ... -> base ->
laser, world = the top of the laser frame's chain, e.g. ``map`` or ``odom``), or a TUM
trajectory file of the robot base. With odometry or a trajectory, the laser's mounting on
the base comes from tf when the bag has it (identity otherwise). Everything is planar (see
:mod:`romap.io._planar_tf`); poses are interpolated linearly to each scan's header stamp.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np

from romap.errors import InputError, RomapError
from romap.io import _rosbag_source as src
from romap.io._planar_tf import FrameTree, compose, interpolate_poses, time_span, within
from romap.io.scan_bounds import ragged_scans
from romap.io.trajectory import read_tum
from romap.scan_log import ScanLog

#: Frame names taken as the robot base on the laser's tf chain, in order of preference.
BASE_FRAMES = ("base_link", "base_footprint", "base")


@dataclass
class _Collected:
    """Messages read from the bag, converted to numbers."""

    scan_topic: str
    times: list[float] = field(default_factory=list)
    frames: list[str] = field(default_factory=list)
    ranges: list[np.ndarray] = field(default_factory=list)
    angles: list[np.ndarray] = field(default_factory=list)
    max_ranges: list[float] = field(default_factory=list)
    odometry: list[tuple[float, float, float, float]] = field(default_factory=list)
    odom_child: str = ""
    tree: FrameTree = field(default_factory=FrameTree)
    bad: dict[str, int] = field(default_factory=dict)  # topic -> non-finite poses dropped


def read_rosbag(path: str | Path, *, scan_topic: str | None = None,
                odom_topic: str | None = None, use_tf: bool = False,
                trajectory: str | Path | None = None, base_frame: str | None = None,
                progress: bool = False) -> ScanLog:
    """Read the laser scans of a ROS bag (ROS 1 ``.bag`` file or ROS 2 bag folder).

    Args:
        path: the bag; for ROS 2 the folder (or a ``.db3``/``.mcap`` file in it).
        scan_topic: LaserScan topic; None = the only one (an error lists them if several).
        odom_topic: nav_msgs/Odometry topic giving the robot pose.
        use_tf: take poses from the tf tree instead.
        trajectory: TUM file of robot-base poses (``t x y z qx qy qz qw``).
        base_frame: robot base frame; None = odometry's child frame, else the first of
            :data:`BASE_FRAMES` on the laser's chain (or the laser frame itself).
        progress: tqdm progress bar on stderr.

    With none of ``odom_topic``/``use_tf``/``trajectory``: the only Odometry topic, else tf.
    Readings that are not finite, below ``range_min`` or at/above ``range_max`` are no return.

    Raises:
        RomapError: ``rosbags`` is not installed. InputError: unreadable bag, no or ambiguous
            LaserScan topic, no pose source, tf frames missing.
    """
    path = Path(path)
    if sum([odom_topic is not None, use_tf, trajectory is not None]) > 1:
        raise RomapError("give only one pose source: odom_topic, use_tf or trajectory")
    with src.open_bag(path) as reader:
        topics = {name: info.msgtype or "" for name, info in reader.topics.items()}
        scan_topic = src.choose_scan_topic(path, topics, scan_topic)
        if odom_topic is None and not use_tf and trajectory is None:
            odom_topic, use_tf = _default_pose_source(path, topics)
        if odom_topic is not None and topics.get(odom_topic) != src.ODOMETRY:
            found = sorted(t for t, typ in topics.items() if typ == src.ODOMETRY)
            raise InputError(path, f"no nav_msgs/Odometry topic {odom_topic!r}; "
                                   f"Odometry topics: {', '.join(found) or 'none'}")
        read = [scan_topic, *([odom_topic] if odom_topic else []),
                *(t for t, typ in topics.items() if typ in src.TF_TYPES)]
        collected = _Collected(scan_topic=scan_topic)
        for topic, stamp, msg in src.messages(path, reader, read, progress):
            _collect(path, collected, topic, stamp, msg, msgtype=topics[topic])
        skipped = {t: reader.topics[t].msgcount for t in topics if t not in read}
    if not collected.times:
        raise InputError(path, f"topic {scan_topic!r} has no messages")
    poses = _Poses(odom_topic, use_tf, trajectory, base_frame)
    return _assemble(path, collected, poses, skipped)


def _default_pose_source(path: Path, topics: dict[str, str]) -> tuple[str | None, bool]:
    """``(odom_topic, use_tf)`` when no source was given: the only Odometry topic, else tf."""
    odoms = sorted(t for t, typ in topics.items() if typ == src.ODOMETRY)
    if len(odoms) == 1:
        return odoms[0], False
    if any(typ in src.TF_TYPES for typ in topics.values()):
        return None, True
    if odoms:
        raise InputError(path, f"{len(odoms)} Odometry topics ({', '.join(odoms)}) and no tf: "
                               "choose one with odom_topic (--odom-topic)")
    raise InputError(path, "no pose source: the bag has no nav_msgs/Odometry and no tf topic; "
                           "give a trajectory file (TUM)")


@dataclass(frozen=True)
class _Poses:
    """Where the poses come from (see :func:`read_rosbag`)."""

    odom_topic: str | None
    use_tf: bool
    trajectory: str | Path | None
    base_frame: str | None


def _collect(path: Path, out: _Collected, topic: str, stamp: float, msg: Any, *,
             msgtype: str) -> None:
    """Add one message (scan, odometry or tf) to ``out``."""
    if topic == out.scan_topic:
        try:
            t, frame, ranges, angles, max_range = src.scan_arrays(msg, stamp)
        except ValueError as err:
            raise InputError(path, f"topic {topic!r}: {err}") from None
        out.times.append(t)
        out.frames.append(frame)
        out.ranges.append(ranges)
        out.angles.append(angles)
        out.max_ranges.append(max_range)
    elif msgtype == src.ODOMETRY:
        q = msg.pose.pose.orientation
        if q.x == q.y == q.z == q.w == 0:  # as the TUM reader: no rotation is given
            raise InputError(path, f"topic {topic!r}: odometry quaternion is zero")
        t, frame, child, pose = src.odometry_pose(msg, stamp)
        if not np.isfinite([t, *pose]).all():
            out.bad[f"{topic}:non-finite"] = out.bad.get(f"{topic}:non-finite", 0) + 1
            return
        out.odometry.append((t, *pose))
        out.odom_child = out.odom_child or child
    else:
        for parent, child, t, pose in src.transforms(msg, stamp):
            if not np.isfinite([t, *pose]).all():
                out.bad[f"{topic}:non-finite"] = out.bad.get(f"{topic}:non-finite", 0) + 1
                continue
            try:
                out.tree.add(parent, child, t, pose, static=topic.endswith("tf_static"))
            except ValueError as err:
                raise InputError(path, f"topic {topic!r}: {err}") from None


def _assemble(path: Path, c: _Collected, p: _Poses, skipped: dict[str, int]) -> ScanLog:
    """The ScanLog: ragged scans and laser/robot poses from the chosen source."""
    odometry = None
    if not p.use_tf:
        if p.trajectory is not None:
            odometry = read_tum(p.trajectory)
        elif c.odometry:
            odometry = np.array(c.odometry, dtype=float)
        else:
            raise InputError(path, f"odometry topic {p.odom_topic!r} has no messages")
    skipped = {**skipped, **c.bad}
    c = _within_poses(path, c, p, odometry, skipped)
    times = np.array(c.times)
    ranges, angles, offsets = ragged_scans(c.ranges, c.angles)
    laser_frames = sorted(set(c.frames))
    frames = np.array(c.frames)
    laser = np.zeros((len(times), 3))
    robot = np.zeros((len(times), 3))
    if odometry is None:
        for frame in laser_frames:
            sel = frames == frame
            laser[sel], robot[sel] = _tf_poses(path, c, frame, p.base_frame, times[sel])
        odometry = np.column_stack([times, robot])
    else:
        base = p.base_frame or c.odom_child or BASE_FRAMES[0]
        if p.base_frame is not None and p.base_frame != c.odom_child and base not in c.tree:
            raise InputError(path, f"base frame {p.base_frame!r} is neither the odometry's "
                             f"child frame ({c.odom_child or 'none'!r}) nor a tf frame")
        robot = interpolate_poses(odometry, times)
        for frame in laser_frames:
            sel = frames == frame
            try:
                laser[sel] = _mount(c.tree, base, frame, robot[sel], times[sel])
            except ValueError as err:
                raise InputError(path, f"tf: {err}") from None
    return ScanLog(times=times, laser_poses=laser, robot_poses=robot, beam_ranges=ranges,
                   beam_angles=angles, offsets=offsets, max_ranges=np.array(c.max_ranges),
                   odometry=odometry,
                   source=f"{path}:{c.scan_topic}", skipped=skipped)


def _within_poses(path: Path, c: _Collected, p: _Poses, odometry: np.ndarray | None,
                  skipped: dict[str, int]) -> _Collected:
    """``c`` with only the scans inside the time span of the pose source: the odometry or
    trajectory samples, or (tf) every moving transform above the scan's frame. Outside it the
    pose would be frozen at the first/last sample; those scans are counted in ``skipped`` as
    ``TOPIC:outside-poses``. InputError when no scan is inside."""
    times = np.array(c.times)
    if odometry is not None:
        inside = within(time_span(odometry), times)
        source = ("the trajectory file" if p.trajectory is not None
                  else f"odometry topic {p.odom_topic!r}")
    else:
        inside = np.ones(len(times), dtype=bool)
        frames = np.array(c.frames)
        for frame in set(c.frames):
            try:  # a frame missing from tf or a cycle is reported by _tf_poses
                span = c.tree.time_span(c.tree.chain(frame)) if frame in c.tree else None
            except ValueError:
                span = None
            if span is not None:
                sel = frames == frame
                inside[sel] = within(span, times[sel])
        source = "the moving tf transforms above the scan frame"
    if inside.all():
        return c
    if not inside.any():
        raise InputError(path, f"none of the {len(times)} scans on {c.scan_topic!r} "
                         f"({times.min():.3f} to {times.max():.3f} s) lies within the time "
                         f"span of {source}, so none has a pose")
    key = f"{c.scan_topic}:outside-poses"
    skipped[key] = skipped.get(key, 0) + int((~inside).sum())
    keep = np.flatnonzero(inside)
    return replace(c, times=[c.times[i] for i in keep], frames=[c.frames[i] for i in keep],
                   ranges=[c.ranges[i] for i in keep], angles=[c.angles[i] for i in keep],
                   max_ranges=[c.max_ranges[i] for i in keep])


def _tf_poses(path: Path, c: _Collected, frame: str, base_frame: str | None,
              times: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """World poses of the laser and of the base at ``times`` from the tf tree."""
    tree = c.tree
    if frame not in tree:
        raise InputError(path, f"frame {frame!r} of {c.scan_topic!r} is not in the bag's tf "
                               "(give odom_topic or trajectory instead)")
    try:
        chain = tree.chain(frame)
    except ValueError as err:
        raise InputError(path, f"tf: {err}") from None
    if not tree.has_dynamic(chain):
        raise InputError(path, f"no moving transform above frame {frame!r} in tf "
                               f"({' -> '.join(chain)}): give odom_topic or trajectory")
    world = chain[-1]
    base = base_frame or next((f for f in BASE_FRAMES if f in chain), frame)
    try:
        return tree.lookup(world, frame, times), tree.lookup(world, base, times)
    except ValueError as err:
        raise InputError(path, f"tf: {err}") from None


def _mount(tree: FrameTree, base: str, frame: str, robot: np.ndarray,
           times: np.ndarray) -> np.ndarray:
    """Laser poses: robot poses composed with the tf transform base -> laser, if known."""
    if frame == base or frame not in tree or base not in tree.chain(frame):
        return robot.copy()
    return compose(robot, tree.lookup(base, frame, times))
