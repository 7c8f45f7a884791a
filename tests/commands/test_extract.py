"""``romap extract`` on a synthetic CARMEN log and on bad input."""

from __future__ import annotations

import json

import numpy as np
import pytest

from romap.cli import main
from tests.scans.raycast import write_flaser
from tests.test_pipeline import corridor_log


@pytest.fixture(scope="module")
def carmen_log(tmp_path_factory):
    path = tmp_path_factory.mktemp("logs") / "corridor.log.gz"
    write_flaser(corridor_log(), path)
    return path


def test_extract_writes_map_and_plot(carmen_log, tmp_path, capsys) -> None:
    out = tmp_path / "map.json"
    plot = tmp_path / "map.png"
    assert main(["extract", str(carmen_log), "--out", str(out), "--plot", str(plot)]) == 0
    doc = json.loads(out.read_text())
    assert len(doc["hallways"]) == 1
    assert abs(doc["hallways"][0]["width"] - 2.0) < 0.05
    assert any(seg["hallway"] == 0 for seg in doc["segments"])
    assert plot.stat().st_size > 1000
    printed = capsys.readouterr().out
    assert "1 hallways" in printed
    assert str(out) in printed


def test_extract_missing_log_is_one_line_error(tmp_path, capsys) -> None:
    missing = tmp_path / "nope.log"
    assert main(["extract", str(missing), "--out", str(tmp_path / "m.json"), "-q"]) == 1
    err = capsys.readouterr().err.strip()
    assert err.startswith("romap extract: error:")
    assert str(missing) in err
    assert "\n" not in err
    assert not (tmp_path / "m.json").exists()


def test_extract_bad_plot_extension(carmen_log, tmp_path, capsys) -> None:
    code = main(["extract", str(carmen_log), "--out", str(tmp_path / "m.json"), "--plot",
                 str(tmp_path / "m.txt"), "-q"])
    assert code == 1
    assert "extension" in capsys.readouterr().err


def test_extract_malformed_log(tmp_path, capsys) -> None:
    bad = tmp_path / "bad.log"
    bad.write_text("FLASER 3 1.0 2.0\n")
    assert main(["extract", str(bad), "--out", str(tmp_path / "m.json"), "-q"]) == 1
    err = capsys.readouterr().err
    assert f"{bad}:1:" in err


def write_ros1_bag(log, path) -> None:
    """The synthetic corridor log as a ROS 1 bag: /scan LaserScans and /odom at every scan."""
    pytest.importorskip("rosbags")
    from tests.io.test_rosbag import Bag  # noqa: PLC0415  (the readers' bag writer)

    bag = Bag(path, 1)
    angles = log.scan_angles(0)
    for i in range(len(log)):
        t = 1.0 + 0.1 * i
        bag.odom("/odom", t, log.laser_poses[i])
        msg = bag.T["sensor_msgs/msg/LaserScan"](
            header=bag.header(t, "laser"), angle_min=float(angles[0]),
            angle_max=float(angles[-1]), angle_increment=float(angles[1] - angles[0]),
            time_increment=0.0, scan_time=0.1, range_min=0.05, range_max=30.0,
            ranges=np.nan_to_num(log.scan_ranges(i), nan=np.inf).astype(np.float32),
            intensities=np.array([], np.float32))
        bag.write("/scan", "sensor_msgs/msg/LaserScan", t, msg)
    bag.close()


def test_extract_from_ros_bag(tmp_path) -> None:
    bag = tmp_path / "corridor.bag"
    write_ros1_bag(corridor_log(), bag)
    out = tmp_path / "map.json"
    assert main(["extract", str(bag), "--odom-topic", "/odom", "--out", str(out), "-q"]) == 0
    doc = json.loads(out.read_text())
    assert len(doc["hallways"]) == 1
    assert abs(doc["hallways"][0]["width"] - 2.0) < 0.05


def test_ros_option_on_carmen_log_is_an_error(carmen_log, tmp_path, capsys) -> None:
    code = main(["extract", str(carmen_log), "--scan-topic", "/scan", "--out",
                 str(tmp_path / "m.json"), "-q"])
    assert code == 1
    assert "scan_topic" in capsys.readouterr().err


def test_bad_output_extension_fails_before_reading(tmp_path, capsys) -> None:
    missing_log = tmp_path / "never-read.log"  # would be an error too, but later
    assert main(["extract", str(missing_log), "--out", str(tmp_path / "m.txt"), "-q"]) == 1
    assert "extension" in capsys.readouterr().err


def test_extract_one_scan_log_notes_the_empty_map(tmp_path, capsys) -> None:
    from tests.scans.raycast import corridor_walls, scan_log  # noqa: PLC0415

    log = tmp_path / "one.log"
    write_flaser(scan_log(corridor_walls(), np.array([[5.0, 0.0, 0.0]])), log)
    assert main(["extract", str(log), "--out", str(tmp_path / "m.json"), "-q"]) == 0
    assert capsys.readouterr().err == (
        f"romap extract: note: no segments were extracted from {log}; the map is empty (a "
        "segment must be seen in at least 2 scans)\n")


def test_extract_unwritable_out_fails_before_reading(carmen_log, tmp_path, capsys,
                                                     monkeypatch) -> None:
    from romap import pipeline  # noqa: PLC0415

    def refuse(*args, **kwargs):
        raise AssertionError("the log was read")

    monkeypatch.setattr(pipeline, "load_log", refuse)
    for flag, out in (("--out", "/proc/m.json"), ("--plot", "/proc/romap/m.png")):
        args = ["--out", str(tmp_path / "m.json"), flag, out] if flag == "--plot" else [flag, out]
        assert main(["extract", str(carmen_log), *args, "-q"]) == 1
        assert capsys.readouterr().err == (
            f"romap extract: error: {out}: cannot write in /proc: No such file or directory\n")
