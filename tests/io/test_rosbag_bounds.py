"""ROS bag findings of the hostile-input review: zero quaternions, an ignored --base-frame,
NaN angle increments, scans beyond the beam limit, library errors outside our wrapping."""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("rosbags")

from romap.errors import InputError
from romap.io.rosbag import read_rosbag
from romap.limits import MAX_BEAMS
from tests.io.test_rosbag import Bag, base


def _bag(tmp_path: Path, *, zero_quaternion: bool = False, ranges: list[float] | None = None,
         increment: float = 0.5) -> Path:
    path = tmp_path / "robot.bag"
    bag = Bag(path, 1)
    for k in range(6):
        t = k / 10
        bag.odom("/odom", t, base(t))
    if zero_quaternion:
        bag.quat = lambda yaw: bag.T["geometry_msgs/msg/Quaternion"](x=0.0, y=0.0, z=0.0, w=0.0)
        bag.odom("/odom", 0.55, base(0.55))
    msg_ranges = [1.0, 2.0] if ranges is None else ranges
    for t in (0.15, 0.25):
        msg = bag.T["sensor_msgs/msg/LaserScan"](
            header=bag.header(t, "laser"), angle_min=-1.0, angle_max=1.5,
            angle_increment=increment, time_increment=0.0, scan_time=0.1, range_min=0.05,
            range_max=30.0, ranges=np.array(msg_ranges, dtype=np.float32),
            intensities=np.array([], np.float32))
        bag.write("/scan", "sensor_msgs/msg/LaserScan", t, msg)
    bag.close()
    return path


def test_a_zero_quaternion_in_odometry_is_refused_as_in_tum(tmp_path: Path) -> None:
    with pytest.raises(InputError, match="topic '/odom': odometry quaternion is zero"):
        read_rosbag(_bag(tmp_path, zero_quaternion=True))


def test_an_unknown_base_frame_with_odometry_is_refused(tmp_path: Path) -> None:
    path = _bag(tmp_path)
    assert len(read_rosbag(path, base_frame="base_link")) == 2
    with pytest.raises(InputError, match="base frame 'nope' is neither the odometry's child "
                       "frame"):
        read_rosbag(path, base_frame="nope")


def test_a_nan_angle_increment_gives_no_returns(tmp_path: Path) -> None:
    log = read_rosbag(_bag(tmp_path, increment=math.nan))
    assert np.isnan(log.padded()[0]).all()


def test_a_scan_beyond_the_beam_limit_is_refused(tmp_path: Path) -> None:
    with pytest.raises(InputError, match=rf"topic '/scan': a scan of {MAX_BEAMS + 1} beams, "
                       rf"more than the {MAX_BEAMS} romap reads"):
        read_rosbag(_bag(tmp_path, ranges=[1.0] * (MAX_BEAMS + 1)))


def test_a_bad_metadata_value_is_one_line(tmp_path: Path) -> None:
    from tests.io.test_rosbag import make_bag  # noqa: PLC0415

    bag = make_bag(tmp_path, 2)
    meta = bag / "metadata.yaml"
    text = meta.read_text()
    assert "message_count:" in text
    meta.write_text(re.sub(r"(message_count:) *[0-9]+", r"\1 x", text))
    with pytest.raises(InputError) as info:
        read_rosbag(bag)
    assert str(info.value).startswith(f"{bag}: cannot read ROS bag: ")
    assert "\n" not in str(info.value)
