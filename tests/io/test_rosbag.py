"""ROS bag reader on small ROS 1 and ROS 2 bags written here with rosbags' writers."""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import numpy as np
import pytest

from romap.errors import InputError, RomapError
from romap.io._planar_tf import compose
from romap.io.trajectory import write_tum

rosbags = pytest.importorskip("rosbags")
from rosbags.rosbag1 import Writer as Writer1  # noqa: E402
from rosbags.rosbag2 import StoragePlugin  # noqa: E402
from rosbags.rosbag2 import Writer as Writer2  # noqa: E402
from rosbags.typesys import Stores, get_types_from_msg, get_typestore  # noqa: E402

from romap.commands._log_options import add_log_options, read_args_log  # noqa: E402
from romap.io.logs import is_rosbag, read_log  # noqa: E402
from romap.io.rosbag import read_rosbag  # noqa: E402

MOUNT = np.array([0.2, 0.1, 0.3])  # laser on base_link
MAP_ODOM = np.array([1.0, -1.0, 0.5])  # odom in map
SCAN_TIMES = (0.25, 0.75, 1.25)
RANGES = [1.0, math.inf, math.nan, 0.01, 30.0, 2.5]  # range_min 0.05, range_max 30


def base(t):
    """Pose of base_link in odom at time t (moves linearly, so interpolation is exact)."""
    return np.array([t, 0.5 * t, 0.1 * t])


class Bag:
    """Writes messages of a few types to a ROS 1 or ROS 2 bag."""

    def __init__(self, path: Path, ros: int, mcap: bool = False):
        self.ros = ros
        if ros == 1:
            self.store = get_typestore(Stores.ROS1_NOETIC)
            self.store.register(get_types_from_msg("geometry_msgs/TransformStamped[] transforms",
                                                   "tf2_msgs/msg/TFMessage"))
            self.writer = Writer1(path)
        else:
            self.store = get_typestore(Stores.ROS2_HUMBLE)
            plugin = StoragePlugin.MCAP if mcap else StoragePlugin.SQLITE3
            self.writer = Writer2(path, version=9, storage_plugin=plugin)
        self.writer.open()
        self.conns = {}
        self.T = self.store.types

    def header(self, t, frame):
        stamp = self.T["builtin_interfaces/msg/Time"](sec=int(t), nanosec=round((t % 1) * 1e9))
        if self.ros == 1:
            return self.T["std_msgs/msg/Header"](seq=0, stamp=stamp, frame_id=frame)
        return self.T["std_msgs/msg/Header"](stamp=stamp, frame_id=frame)

    def quat(self, yaw):
        return self.T["geometry_msgs/msg/Quaternion"](x=0.0, y=0.0, z=math.sin(yaw / 2),
                                                      w=math.cos(yaw / 2))

    def write(self, topic, msgtype, t, msg):
        if topic not in self.conns:
            self.conns[topic] = self.writer.add_connection(topic, msgtype, typestore=self.store)
        data = (self.store.serialize_ros1(msg, msgtype) if self.ros == 1
                else self.store.serialize_cdr(msg, msgtype))
        self.writer.write(self.conns[topic], round(t * 1e9), data)

    def scan(self, topic, t, frame="laser", ranges=RANGES, stamp=None):
        msg = self.T["sensor_msgs/msg/LaserScan"](
            header=self.header(t if stamp is None else stamp, frame), angle_min=-1.0,
            angle_max=1.5, angle_increment=0.5, time_increment=0.0, scan_time=0.1,
            range_min=0.05, range_max=30.0,
            ranges=np.array(ranges, dtype=np.float32), intensities=np.array([], np.float32))
        self.write(topic, "sensor_msgs/msg/LaserScan", t, msg)

    def odom(self, topic, t, pose):
        T = self.T
        point = T["geometry_msgs/msg/Point"](x=pose[0], y=pose[1], z=0.0)
        vec = T["geometry_msgs/msg/Vector3"](x=0.0, y=0.0, z=0.0)
        msg = T["nav_msgs/msg/Odometry"](
            header=self.header(t, "odom"), child_frame_id="base_link",
            pose=T["geometry_msgs/msg/PoseWithCovariance"](
                pose=T["geometry_msgs/msg/Pose"](position=point, orientation=self.quat(pose[2])),
                covariance=np.zeros(36)),
            twist=T["geometry_msgs/msg/TwistWithCovariance"](
                twist=T["geometry_msgs/msg/Twist"](linear=vec, angular=vec),
                covariance=np.zeros(36)))
        self.write(topic, "nav_msgs/msg/Odometry", t, msg)

    def tf(self, topic, t, edges):
        T = self.T
        tfs = [T["geometry_msgs/msg/TransformStamped"](
            header=self.header(t, parent), child_frame_id=child,
            transform=T["geometry_msgs/msg/Transform"](
                translation=T["geometry_msgs/msg/Vector3"](x=p[0], y=p[1], z=0.0),
                rotation=self.quat(p[2])))
            for parent, child, p in edges]
        self.write(topic, "tf2_msgs/msg/TFMessage", t, T["tf2_msgs/msg/TFMessage"](transforms=tfs))

    def close(self):
        self.writer.close()


def make_bag(tmp_path: Path, ros: int, *, second_scan_topic=False, tf=True, odom=True,
             mcap=False) -> Path:
    path = tmp_path / ("robot.bag" if ros == 1 else "robot_bag")
    bag = Bag(path, ros, mcap)
    if tf:
        bag.tf("/tf_static", 0.0, [("/base_link", "laser", MOUNT)])
    for k in range(21):  # odometry and tf at 10 Hz over 2 s, scans between two samples
        t = k / 10
        if odom:
            bag.odom("/odom", t, base(t))
        if tf:
            bag.tf("/tf", t, [("odom", "base_link", base(t))] +
                   ([("map", "odom", MAP_ODOM)] if k % 10 == 0 else []))
        if k in (2, 7, 12):
            bag.scan("/scan", t + 0.05)
            if second_scan_topic:
                bag.scan("/scan_rear", t + 0.05)
    bag.close()
    return path


def expected_robot(world=None):
    poses = np.array([base(t) for t in SCAN_TIMES])
    return poses if world is None else compose(np.tile(world, (len(poses), 1)), poses)


@pytest.mark.parametrize("ros", [1, 2])
def test_odometry_poses_with_tf_mounting(tmp_path, ros):
    log = read_rosbag(make_bag(tmp_path, ros), odom_topic="/odom")
    assert log.times == pytest.approx(SCAN_TIMES)
    assert log.robot_poses == pytest.approx(expected_robot(), abs=1e-9)
    laser = compose(expected_robot(), np.tile(MOUNT, (3, 1)))
    assert log.laser_poses == pytest.approx(laser, abs=1e-9)
    assert log.padded()[1][0] == pytest.approx([-1.0, -0.5, 0.0, 0.5, 1.0, 1.5])
    r = log.padded()[0][0]
    assert r[0] == 1.0 and r[5] == 2.5
    assert np.isnan(r[1:5]).all()  # inf, nan, below range_min, at range_max
    assert log.max_ranges.tolist() == [30.0] * 3
    assert len(log.odometry) == 21


@pytest.mark.parametrize("ros", [1, 2])
def test_tf_poses_in_map(tmp_path, ros):
    log = read_rosbag(make_bag(tmp_path, ros), use_tf=True)
    robot = expected_robot(MAP_ODOM)
    assert log.robot_poses == pytest.approx(robot, abs=1e-9)
    assert log.laser_poses == pytest.approx(compose(robot, np.tile(MOUNT, (3, 1))), abs=1e-9)


def test_default_pose_source_is_the_only_odometry(tmp_path):
    log = read_rosbag(make_bag(tmp_path, 2))
    assert log.robot_poses == pytest.approx(expected_robot(), abs=1e-9)
    assert log.skipped == {}


def test_default_pose_source_without_odometry_is_tf(tmp_path):
    log = read_rosbag(make_bag(tmp_path, 1, odom=False))
    assert log.robot_poses == pytest.approx(expected_robot(MAP_ODOM), abs=1e-9)


def test_trajectory_file(tmp_path):
    traj = np.array([[0.0, 5.0, 5.0, 1.0], [2.0, 7.0, 5.0, 1.0]])
    write_tum(tmp_path / "traj.tum", traj)
    log = read_rosbag(make_bag(tmp_path, 2), trajectory=tmp_path / "traj.tum")
    robot = np.array([[5.0 + t, 5.0, 1.0] for t in SCAN_TIMES])
    assert log.robot_poses == pytest.approx(robot, abs=1e-9)
    assert log.laser_poses == pytest.approx(compose(robot, np.tile(MOUNT, (3, 1))), abs=1e-9)


def test_no_tf_means_laser_at_base(tmp_path):
    log = read_rosbag(make_bag(tmp_path, 2, tf=False))
    assert log.laser_poses == pytest.approx(log.robot_poses)
    with pytest.raises(InputError, match="frame 'laser' of '/scan' is not in the bag's tf"):
        read_rosbag(tmp_path / "robot_bag", use_tf=True)


def test_scan_topic_choice(tmp_path):
    path = make_bag(tmp_path, 2, second_scan_topic=True)
    with pytest.raises(InputError, match=r"2 LaserScan topics \(/scan, /scan_rear\): choose"):
        read_rosbag(path)
    assert len(read_rosbag(path, scan_topic="/scan_rear")) == 3
    with pytest.raises(InputError, match=r"'/odom' is not a LaserScan topic; LaserScan topics: "
                                         r"/scan, /scan_rear"):
        read_rosbag(path, scan_topic="/odom")
    with pytest.raises(InputError, match=r"'/x' is not in the bag"):
        read_rosbag(path, scan_topic="/x")
    with pytest.raises(InputError, match="no nav_msgs/Odometry topic '/scan'"):
        read_rosbag(path, scan_topic="/scan", odom_topic="/scan")
    with pytest.raises(RomapError, match="only one pose source"):
        read_rosbag(path, odom_topic="/odom", use_tf=True)


def test_no_or_ambiguous_pose_source(tmp_path):
    bag = Bag(tmp_path / "s.bag", 1)
    bag.scan("/scan", 1.0)
    bag.close()
    with pytest.raises(InputError, match="no pose source"):
        read_rosbag(tmp_path / "s.bag")
    bag = Bag(tmp_path / "o.bag", 1)
    bag.scan("/scan", 1.0)
    bag.odom("/odom", 1.0, base(1.0))
    bag.odom("/odom_filtered", 1.0, base(1.0))
    bag.close()
    with pytest.raises(InputError, match=r"2 Odometry topics \(/odom, /odom_filtered\) and no tf"):
        read_rosbag(tmp_path / "o.bag")
    log = read_rosbag(tmp_path / "o.bag", odom_topic="/odom_filtered")
    assert log.skipped == {"/odom": 1}


def test_bag_without_laser(tmp_path):
    bag = Bag(tmp_path / "b.bag", 1)
    bag.odom("/odom", 1.0, base(1.0))
    bag.close()
    with pytest.raises(InputError, match=r"no sensor_msgs/LaserScan topic; topics: /odom "
                                         r"\(nav_msgs/msg/Odometry\)"):
        read_rosbag(tmp_path / "b.bag")


def test_bad_bags(tmp_path):
    (tmp_path / "junk.bag").write_bytes(b"#ROSBAG V2.0\nnot really")
    with pytest.raises(InputError, match="cannot read ROS bag"):
        read_rosbag(tmp_path / "junk.bag")
    (tmp_path / "empty").mkdir()
    with pytest.raises(InputError, match=r"folder without metadata\.yaml"):
        read_rosbag(tmp_path / "empty")
    with pytest.raises(InputError, match="no such file"):
        read_rosbag(tmp_path / "none.bag")


def test_mcap_storage_and_progress(tmp_path, capsys):
    log = read_rosbag(make_bag(tmp_path, 2, mcap=True), use_tf=True, progress=True)
    assert log.robot_poses == pytest.approx(expected_robot(MAP_ODOM), abs=1e-9)
    assert "robot_bag" in capsys.readouterr().err


def test_header_stamp_is_the_time_unless_zero(tmp_path):
    bag = Bag(tmp_path / "z.bag", 1)
    bag.odom("/odom", 0.0, base(0.0))
    bag.odom("/odom", 2.0, base(2.0))
    bag.scan("/scan", 0.5, stamp=0.0)
    bag.scan("/scan", 0.6, stamp=1.5, ranges=[1.0, 2.0])
    bag.close()
    log = read_rosbag(tmp_path / "z.bag")
    assert log.times == pytest.approx([0.5, 1.5])
    assert log.robot_poses[1] == pytest.approx(base(1.5))
    assert log.widths.tolist() == [6, 2]  # ragged: each scan keeps its own beams
    assert log.beam_ranges.shape == log.beam_angles.shape == (8,)


def test_storage_file_stands_for_its_folder(tmp_path):
    path = make_bag(tmp_path, 2)
    db = next(path.glob("*.db3"))
    assert len(read_rosbag(db)) == 3


def test_missing_rosbags_is_a_clear_error(tmp_path, monkeypatch):
    monkeypatch.setitem(sys.modules, "rosbags", None)
    with pytest.raises(RomapError, match=r"pip install 'romap\[ros\]'"):
        read_rosbag(tmp_path / "x.bag")


def test_read_log_dispatches(tmp_path):
    bag = make_bag(tmp_path, 1)
    assert is_rosbag(bag)
    assert len(read_log(bag, odom_topic="/odom", lenient=False)) == 3
    carmen = tmp_path / "log.txt"
    carmen.write_text("FLASER 2 1.0 2.0 0 0 0 0 0 0 1.0 host 1.0\n")
    assert not is_rosbag(carmen)
    assert len(read_log(carmen, lenient=True, scan_topic=None)) == 1
    renamed = tmp_path / "bagfile"
    renamed.write_bytes(bag.read_bytes())
    assert is_rosbag(renamed)
    with pytest.raises(InputError, match=r"ROS 1 bag must be named \*\.bag"):
        read_log(renamed)
    with pytest.raises(InputError, match="option 'scan_topic' applies to ROS bag files"):
        read_log(carmen, scan_topic="/scan")
    with pytest.raises(InputError, match="option 'lenient' applies to CARMEN files"):
        read_log(bag, lenient=True)
    with pytest.raises(TypeError, match="unexpected option"):
        read_log(carmen, colour="red")


def test_cli_log_options(tmp_path):
    parser = argparse.ArgumentParser()
    add_log_options(parser)
    bag = make_bag(tmp_path, 1)
    args = parser.parse_args([str(bag), "--tf"])
    assert read_args_log(args, progress=False).robot_poses == pytest.approx(
        expected_robot(MAP_ODOM), abs=1e-9)
    carmen = tmp_path / "log.txt"
    carmen.write_text("FLASER 2 1.0 2.0 0 0 0 0 0 0 1.0 host 1.0\nFLASER 1 x\n")
    args = parser.parse_args([str(carmen), "--lenient", "--max-range", "1.5"])
    log = read_args_log(args, progress=False)
    assert log.skipped == {"FLASER:malformed": 1} and np.isnan(log.padded()[0][0, 1])
    with pytest.raises(InputError, match="option 'use_tf' applies to ROS bag files"):
        read_args_log(parser.parse_args([str(carmen), "--tf"]), progress=False)


def test_non_finite_odometry_dropped_and_tf_cycle(tmp_path):
    bag = Bag(tmp_path / "n.bag", 1)
    bag.odom("/odom", 0.0, base(0.0))
    bag.odom("/odom", 1.0, (math.nan, 0.0, 0.0))
    bag.odom("/odom", 2.0, base(2.0))
    bag.scan("/scan", 1.0)
    bag.tf("/tf", 0.0, [("laser", "base_link", (0.0, 0.0, 0.0))])
    bag.tf("/tf", 0.5, [("base_link", "laser", (0.0, 0.0, 0.0))])
    bag.close()
    with pytest.raises(InputError, match=r"tf: the frames above .laser. form a cycle"):
        read_rosbag(tmp_path / "n.bag", odom_topic="/odom")
    bag = Bag(tmp_path / "m.bag", 1)
    bag.odom("/odom", 0.0, base(0.0))
    bag.odom("/odom", 1.0, (math.nan, 0.0, 0.0))
    bag.odom("/odom", 2.0, base(2.0))
    bag.scan("/scan", 1.0)
    bag.close()
    log = read_rosbag(tmp_path / "m.bag")
    assert log.skipped == {"/odom:non-finite": 1}
    assert log.robot_poses[0] == pytest.approx(base(1.0))


def test_scans_outside_the_trajectory_are_skipped(tmp_path):
    """A TUM file covering only part of the run: scans outside it are not given frozen poses."""
    traj = np.array([[0.5, 5.0, 5.0, 1.0], [1.0, 5.5, 5.0, 1.0]])
    write_tum(tmp_path / "part.tum", traj)
    bag = make_bag(tmp_path, 2)
    log = read_rosbag(bag, trajectory=tmp_path / "part.tum")
    assert log.times == pytest.approx([0.75])
    assert log.robot_poses == pytest.approx(np.array([[5.25, 5.0, 1.0]]), abs=1e-9)
    assert log.skipped == {"/odom": 21, "/scan:outside-poses": 2}
    write_tum(tmp_path / "other.tum", traj + np.array([100.0, 0, 0, 0]))
    with pytest.raises(InputError) as info:
        read_rosbag(bag, trajectory=tmp_path / "other.tum")
    assert str(info.value) == (f"{bag}: none of the 3 scans on '/scan' "
                               "(0.250 to 1.250 s) lies within the time span of the trajectory "
                               "file, so none has a pose")


@pytest.mark.parametrize("use_tf", [False, True])
def test_odometry_or_tf_starting_late(tmp_path, use_tf):
    bag = Bag(tmp_path / "late.bag", 1)
    bag.tf("/tf_static", 0.0, [("base_link", "laser", MOUNT)])
    bag.scan("/scan", 0.2)
    for k in range(5, 11):
        t = k / 10
        bag.odom("/odom", t, base(t))
        bag.tf("/tf", t, [("odom", "base_link", base(t))])
        if k == 7:
            bag.scan("/scan", 0.75)
    bag.scan("/scan", 1.5)
    bag.close()
    log = read_rosbag(tmp_path / "late.bag", **({"use_tf": True} if use_tf
                                                   else {"odom_topic": "/odom"}))
    assert log.times == pytest.approx([0.75])
    assert log.robot_poses == pytest.approx(base(0.75)[None], abs=1e-9)
    assert log.skipped == {"/scan:outside-poses": 2, **({"/odom": 6} if use_tf else {})}
