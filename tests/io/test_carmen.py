"""CARMEN reader on small hand-made logs: layouts, beam geometry, no-return rule, errors."""

from __future__ import annotations

import bz2
import gzip
import lzma
import math
from pathlib import Path

import numpy as np
import pytest

from romap.errors import InputError
from romap.io._carmen_messages import old_laser_geometry
from romap.io.carmen import interpolate_poses, read_carmen


def flaser(ranges, pose=(1.0, 2.0, 0.5), odom=(1.1, 2.1, 0.6), t=10.0, name="FLASER") -> str:
    body = " ".join(str(r) for r in ranges)
    p, o = " ".join(map(str, pose)), " ".join(map(str, odom))
    return f"{name} {len(ranges)} {body} {p} {o} {t} host {t}"


def header(n, start=-1.5, fov=3.0, res=0.5, max_range=20.0) -> str:
    return f"0 {start} {fov} {res} {max_range} 0.01 0 {n}"


def robotlaser(ranges, laser=(1.0, 2.0, 0.5), robot=(0.9, 2.0, 0.5), t=10.0, k=1, **geo) -> str:
    body = " ".join(str(r) for r in ranges)
    pl, pr = " ".join(map(str, laser)), " ".join(map(str, robot))
    return (f"ROBOTLASER{k} {header(len(ranges), **geo)} {body} 0 {pl} {pr} "
            f"0 0 0.5 0.3 1000000 {t} host {t}")


def rawlaser(ranges, t=10.0, k=1, **geo) -> str:
    body = " ".join(str(r) for r in ranges)
    return f"RAWLASER{k} {header(len(ranges), **geo)} {body} 2 7 8 {t} host {t}"


def odom(x, y, th, t) -> str:
    return f"ODOM {x} {y} {th} 0 0 0 {t} host {t}"


def write(tmp_path: Path, lines, name="log.txt", compress=False) -> Path:
    path = tmp_path / name
    data = ("\n".join(lines) + "\n").encode()
    path.write_bytes(gzip.compress(data) if compress else data)
    return path


@pytest.mark.parametrize(("n", "first_deg", "step_deg", "last_deg"),
                         [(180, -90, 1.0, 89.0), (181, -90, 1.0, 90.0), (360, -90, 0.5, 89.5),
                          (361, -90, 0.5, 90.0), (91, -90, 2.0, 90.0), (400, -50, 0.25, 49.75),
                          (401, -50, 0.25, 50.0), (1, -90, 0.0, -90.0)])
def test_flaser_beam_rule(tmp_path, n, first_deg, step_deg, last_deg):
    log = read_carmen(write(tmp_path, [flaser([1.0] * n)]))
    angles = np.degrees(log.padded()[1][0])
    assert angles[0] == pytest.approx(first_deg)
    assert np.diff(angles) == pytest.approx(np.full(n - 1, step_deg))
    assert angles[-1] == pytest.approx(last_deg)
    assert math.degrees(old_laser_geometry(n)[0]) == pytest.approx(first_deg)


def test_flaser_fields(tmp_path):
    log = read_carmen(write(tmp_path, ["# comment", "", flaser([1.0, 2.0, 3.0]),
                                       odom(1, 2, 3, 9.5)]))
    assert len(log) == 1
    assert log.times.tolist() == [10.0]
    assert log.laser_poses.tolist() == [[1.0, 2.0, 0.5]]
    assert log.robot_poses.tolist() == [[1.1, 2.1, 0.6]]
    assert log.padded()[0].tolist() == [[1.0, 2.0, 3.0]]
    assert log.odometry.tolist() == [[9.5, 1.0, 2.0, 3.0]]
    pts = log.points(0)
    expect = np.array([1.0, 2.0]) + 1.0 * np.array([math.cos(0.5 - math.pi / 2),
                                                    math.sin(0.5 - math.pi / 2)])
    assert pts[0] == pytest.approx(expect)


def test_robotlaser_geometry_and_poses(tmp_path):
    log = read_carmen(write(tmp_path, [robotlaser([1.0, 2.0, 3.0, 25.0], start=-1.0, res=0.25,
                                                  max_range=20.0)]))
    assert log.padded()[1][0] == pytest.approx([-1.0, -0.75, -0.5, -0.25])
    assert log.laser_poses.tolist() == [[1.0, 2.0, 0.5]]
    assert log.robot_poses.tolist() == [[0.9, 2.0, 0.5]]
    assert log.max_ranges.tolist() == [20.0]
    assert np.isnan(log.padded()[0][0, 3])


def test_rawlaser_poses_from_odometry_and_mounting(tmp_path):
    lines = ["PARAM robot_frontlaser_offset 0.5 host 0", odom(0, 0, 0, 0.0), odom(1, 2, 0.5, 1.0),
             rawlaser([1.0, 2.0], t=0.5)]
    log = read_carmen(write(tmp_path, lines))
    assert log.robot_poses[0] == pytest.approx([0.5, 1.0, 0.25])
    assert log.laser_poses[0] == pytest.approx([0.5 + 0.5 * math.cos(0.25),
                                                1.0 + 0.5 * math.sin(0.25), 0.25])


def test_heading_interpolates_across_pi():
    odo = np.array([[0.0, 0, 0, math.pi - 0.1], [1.0, 0, 0, -math.pi + 0.1], [2.0, 0, 0, 0.0]])
    poses = interpolate_poses(odo, np.array([0.5, -1.0, 5.0]))
    assert abs(abs(poses[0, 2]) - math.pi) < 1e-9
    assert poses[1, 2] == pytest.approx(math.pi - 0.1)  # before the first: first pose
    assert poses[2, 2] == pytest.approx(0.0, abs=1e-12)  # after the last: last pose (wrapped)


def test_rawlaser_without_odometry(tmp_path):
    with pytest.raises(InputError, match="no ODOM"):
        read_carmen(write(tmp_path, [rawlaser([1.0])]))


def test_no_return_rule(tmp_path):
    lines = [flaser(["nan", "inf", "-1", "0", "81.91", "81.83", "79.99", "80", "1.5"])]
    log = read_carmen(write(tmp_path, lines))
    assert np.isnan(log.padded()[0][0, :6]).all()
    assert log.padded()[0][0, 6] == 79.99
    assert np.isnan(log.padded()[0][0, 7])
    assert log.padded()[0][0, 8] == 1.5
    assert log.max_ranges.tolist() == [80.0]


def test_repeated_largest_reading_is_a_sentinel(tmp_path):
    lines = [flaser([50.0, 3.0, 50.0]), flaser([4.0, 49.9, 2.0])]
    log = read_carmen(write(tmp_path, lines))
    assert log.max_ranges.tolist() == [50.0, 50.0]
    assert np.isnan(log.padded()[0][0, [0, 2]]).all()
    assert log.padded()[0][1, 1] == 49.9
    once = read_carmen(write(tmp_path, [flaser([50.0, 3.0]), flaser([4.0, 2.0])], "b.txt"))
    assert once.max_ranges.tolist() == [80.0, 80.0]
    assert once.padded()[0][0, 0] == 50.0


def test_max_range_override(tmp_path):
    log = read_carmen(write(tmp_path, [flaser([5.0, 10.0, 20.0])]), max_range=10.0)
    assert log.padded()[0][0, 0] == 5.0
    assert np.isnan(log.padded()[0][0, 1:]).all()
    with pytest.raises(InputError, match="max_range"):
        read_carmen(tmp_path / "log.txt", max_range=-1.0)


def test_sick_codes_below_message_maximum(tmp_path):
    log = read_carmen(write(tmp_path, [robotlaser([81.91, 81.83, 79.0], max_range=81.92)]))
    assert log.max_ranges.tolist() == [80.0]
    assert np.isnan(log.padded()[0][0, :2]).all() and log.padded()[0][0, 2] == 79.0


def test_unknown_messages_counted(tmp_path):
    lines = ["PARAM a b c", "SYNC x", "NEFF 30", "NEFF 31", flaser([1.0]), "TRUEPOS 1 2 3"]
    log = read_carmen(write(tmp_path, lines))
    assert log.skipped == {"PARAM": 1, "SYNC": 1, "NEFF": 2, "TRUEPOS": 1}


def test_duplicate_families_read_once(tmp_path):
    lines = [rawlaser([1.0, 2.0], t=1.0), robotlaser([1.0, 2.0], t=1.0),
             flaser([1.0, 2.0], t=1.0), odom(0, 0, 0, 1.0)]
    log = read_carmen(write(tmp_path, lines))
    assert len(log) == 1
    assert log.robot_poses.tolist() == [[0.9, 2.0, 0.5]]  # from ROBOTLASER1
    assert log.skipped == {"FLASER:duplicate": 1, "RAWLASER1:duplicate": 1}


def test_laser_choice(tmp_path):
    lines = [flaser([1.0], t=1.0), flaser([2.0, 3.0], t=2.0, name="RLASER")]
    path = write(tmp_path, lines)
    front = read_carmen(path)
    assert front.padded()[0].tolist() == [[1.0]]
    assert front.skipped == {"RLASER:other-laser": 1}
    rear = read_carmen(path, laser=2)
    assert rear.padded()[0].tolist() == [[2.0, 3.0]]
    with pytest.raises(InputError, match=r"no scans of laser 3; the log has laser\(s\) \[1, 2\]"):
        read_carmen(path, laser=3)


def test_gzip_detected_by_magic_bytes(tmp_path):
    zipped = write(tmp_path, [flaser([1.0, 2.0])], name="log.txt", compress=True)
    plain = write(tmp_path, [flaser([1.0, 2.0])], name="plain.gz")
    assert read_carmen(zipped).padded()[0].tolist() == read_carmen(plain).padded()[0].tolist()


@pytest.mark.parametrize("compress", [bz2.compress, lzma.compress])
def test_bzip2_and_xz(tmp_path, compress):
    text = ("\n".join([flaser([1.0, 2.0]), flaser([3.0, 4.0], t=11.0)]) + "\n").encode()
    (tmp_path / "log").write_bytes(compress(text))
    assert read_carmen(tmp_path / "log").padded()[0].tolist() == [[1.0, 2.0], [3.0, 4.0]]


def test_progress_bar_on_stderr(tmp_path, capsys):
    path = write(tmp_path, [flaser([1.0])] * 5000, compress=True)
    assert len(read_carmen(path, progress=True)) == 5000
    assert "log.txt" in capsys.readouterr().err


@pytest.mark.parametrize(("line", "message"), [
    (flaser([1.0] * 12 + ["abc"]), r"log.txt:2: FLASER: field 'range\[12\]' is not a number 'abc'"),
    ("FLASER 180 " + " ".join(["1"] * 110), r":2: FLASER: expected 191 fields for FLASER with 180 "
                                            r"beams \(at least 189\), got 112"),
    ("FLASER x 1 2", r"field 'num_readings' is not an integer 'x'"),
    ("FLASER -3 1 2", r"field 'num_readings' must be in 1\.\.100000, got -3"),
    (flaser([1.0], pose=(1.0, "nan", 0.0)), r"field 'y' is not finite"),
    (flaser([1.0], t="t"), r"field 'ipc_timestamp' is not a number 't'"),
    (robotlaser([1.0], max_range=0.0), r"ROBOTLASER1: field 'maximum_range' must be positive"),
    (robotlaser([1.0], start="s"), r"field 'start_angle' is not a number 's'"),
    (robotlaser([1.0]).replace(" 0.5 0.3 ", " 0.5 "),
     r"field 'ipc_timestamp' is not a number 'host'"),
    (robotlaser([1.0]).replace(" 0.5 0.3 1000000 ", " "),
     r"expected 25 fields for ROBOTLASER1 with 1 beams and 0 remissions \(at least 23\), got 22"),
    (rawlaser([1.0]).replace(" 2 7 8 ", " 2 7 x "), r"field 'remission\[1\]' is not a number"),
    ("RAWLASER2 0 1", r"expected at least 9 fields for RAWLASER2, got 3"),
    ("ODOM 1 2 3", r"ODOM: expected 10 fields for ODOM \(at least 8\), got 4"),
])
def test_malformed_lines(tmp_path, line, message):
    path = write(tmp_path, [flaser([1.0]), line])
    with pytest.raises(InputError, match=message) as info:
        read_carmen(path)
    assert info.value.line == 2
    assert "\n" not in str(info.value)
    log = read_carmen(path, lenient=True)
    assert len(log) == 1
    assert sum(v for k, v in log.skipped.items() if k.endswith(":malformed")) == 1


def test_empty_and_laserless_files(tmp_path):
    with pytest.raises(InputError, match="empty file"):
        read_carmen(write(tmp_path, [], name="empty"))
    (tmp_path / "zero").write_bytes(b"")
    with pytest.raises(InputError, match="empty file"):
        read_carmen(tmp_path / "zero")
    with pytest.raises(InputError, match="no laser message found"):
        read_carmen(write(tmp_path, ["# only", odom(0, 0, 0, 0)], name="odom"))
    with pytest.raises(InputError, match="no such file"):
        read_carmen(tmp_path / "missing")
    with pytest.raises(InputError, match="is a directory"):
        read_carmen(tmp_path)


def test_truncated_gzip(tmp_path):
    data = gzip.compress(("\n".join([flaser([1.0, 2.0])] * 2000) + "\n").encode())
    path = tmp_path / "cut.gz"
    path.write_bytes(data[: len(data) // 2])
    with pytest.raises(InputError, match="corrupt or truncated compressed data"):
        read_carmen(path)
    log = read_carmen(path, lenient=True)
    assert 0 < len(log) < 2000
    assert log.skipped["<corrupt end of file>"] == 1


def test_rawlaser_outside_odometry_is_skipped_not_frozen(tmp_path):
    lines = [rawlaser([1.0], t=0.5), odom(0, 0, 0, 1.0), rawlaser([2.0], t=1.5),
             odom(2, 0, 0, 2.0), rawlaser([3.0], t=2.0), rawlaser([4.0], t=3.0)]
    log = read_carmen(write(tmp_path, lines))
    assert log.times.tolist() == [1.5, 2.0]  # on the span's ends still interpolated
    assert log.robot_poses[:, 0].tolist() == [1.0, 2.0]
    assert log.padded()[0][:, 0].tolist() == [2.0, 3.0]
    assert log.skipped == {"RAWLASER1:outside-odometry": 2}


def test_no_rawlaser_within_odometry(tmp_path):
    path = write(tmp_path, [odom(0, 0, 0, 5.0), odom(1, 0, 0, 6.0), rawlaser([1.0], t=1.0),
                            rawlaser([1.0], t=2.0)])
    with pytest.raises(InputError) as info:
        read_carmen(path)
    assert str(info.value) == (f"{path}: none of the 2 RAWLASER1 scans (1.000 to 2.000 s) lies "
                               "within the ODOM time span (5.000 to 6.000 s), so none has a "
                               "pose")
