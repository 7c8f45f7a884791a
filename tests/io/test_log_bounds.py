"""Bounded memory and clear errors for robot logs (issue 15, section 2): beams per scan, ragged
scans (no padding to the widest), line length, pose range, and options that used to be ignored."""

from __future__ import annotations

import argparse
import gzip
from pathlib import Path

import numpy as np
import pytest

from romap.commands._log_options import add_log_options, read_args_log
from romap.errors import InputError
from romap.io import _compressed, read_log
from romap.io.carmen import read_carmen
from romap.limits import MAX_BEAMS, MAX_POSE_COORDINATE
from tests.io.test_carmen import flaser


def _log(tmp_path: Path, lines: list[str], name: str = "log.txt") -> Path:
    path = tmp_path / name
    data = ("\n".join(lines) + "\n").encode()
    path.write_bytes(gzip.compress(data) if name.endswith(".gz") else data)
    return path


def test_one_wide_scan_among_narrow_ones_is_read_in_memory_of_its_beams(tmp_path: Path) -> None:
    wide = [round(x, 3) for x in np.linspace(2.0, 3.0, 5000)]
    lines = [flaser([1.0], t=float(k)) for k in range(2000)] + [flaser(wide, t=2000.0)]
    log = read_carmen(_log(tmp_path, lines))
    assert len(log) == 2001 and log.beam_ranges.shape == (2000 + 5000,)  # no padding
    assert log.widths[:2000].tolist() == [1] * 2000 and log.widths[2000] == 5000
    assert log.scan_ranges(2000).tolist() == wide and log.scan_ranges(7).tolist() == [1.0]
    assert log.scan_angles(2000)[[0, -1]] == pytest.approx([-np.pi / 2, np.pi / 2])


def test_scans_of_different_widths_keep_their_own_beams(tmp_path: Path) -> None:
    lines = [flaser([1.0] * (180 + k % 2 * 180), t=float(k)) for k in range(10)]
    log = read_carmen(_log(tmp_path, lines))
    assert log.widths.tolist() == [180, 360] * 5
    ranges, _ = log.padded()
    assert ranges.shape == (10, 360) and np.isnan(ranges[0, 180:]).all()


def test_a_scan_of_more_beams_than_the_limit_is_refused(tmp_path: Path) -> None:
    path = _log(tmp_path, [flaser([1.0] * (MAX_BEAMS + 65))])
    with pytest.raises(InputError, match=rf"log.txt:1: FLASER: {MAX_BEAMS + 76} fields, more "
                       rf"than a scan of {MAX_BEAMS} beams"):
        read_carmen(path)


@pytest.mark.parametrize("name", ["log.txt", "log.txt.gz"])
def test_a_line_longer_than_the_limit_is_never_held_whole(tmp_path: Path, name: str,
                                                           monkeypatch: pytest.MonkeyPatch
                                                           ) -> None:
    monkeypatch.setattr(_compressed, "MAX_LINE_CHARS", 1000)
    lines = [flaser([1.0, 2.0], t=1.0), "FLASER 1 " + "1" * 5000, flaser([1.0, 2.0], t=2.0)]
    path = _log(tmp_path, lines, name)
    with pytest.raises(InputError, match=rf"{name}:2: line longer than 1000 characters"):
        read_carmen(path)
    log = read_carmen(path, lenient=True)
    assert len(log) == 2 and log.skipped == {"<line too long>": 1}


def test_poses_beyond_the_coordinate_limit_are_refused(tmp_path: Path) -> None:
    far = MAX_POSE_COORDINATE * 10
    path = _log(tmp_path, [flaser([1.0], t=1.0), flaser([1.0], pose=(far, 0, 0), t=2.0)])
    with pytest.raises(InputError, match=r"laser pose 2 at \(1e\+06, 0\) m is beyond"):
        read_log(path)


@pytest.mark.parametrize(("flag", "message"), [
    (["--laser", "0"], r"no scans of laser 0"),
    (["--max-range", "0"], r"max_range must be a positive number of metres \(at most 10000\), "
     r"got 0.0"),
])
def test_zero_options_reach_the_reader(tmp_path: Path, flag: list[str], message: str) -> None:
    parser = argparse.ArgumentParser()
    add_log_options(parser)
    path = _log(tmp_path, [flaser([1.0, 2.0], t=1.0), flaser([1.0, 2.0], t=2.0)])
    with pytest.raises(InputError, match=message):
        read_args_log(parser.parse_args([str(path), *flag]), progress=False)


def test_absurd_ros_ranges_are_no_return() -> None:
    from types import SimpleNamespace  # noqa: PLC0415

    from romap.io._rosbag_source import scan_arrays  # noqa: PLC0415

    header = SimpleNamespace(stamp=SimpleNamespace(sec=1, nanosec=0), frame_id="laser")
    msg = SimpleNamespace(ranges=[1.0, 1e30, 5e3], angle_min=0.0, angle_increment=0.1,
                          range_min=0.0, range_max=float("inf"), header=header)
    _, _, ranges, _, _ = scan_arrays(msg, 1.0)
    assert ranges[0] == 1.0 and np.isnan(ranges[1]) and ranges[2] == 5e3


def test_python_only_number_syntax_is_refused_in_logs(tmp_path: Path) -> None:
    from romap.io.trajectory import parse_tum  # noqa: PLC0415

    with pytest.raises(InputError, match=r"log.txt:1: FLASER: field 'range\[0\]' is not a "
                       r"number '1_0'"):
        read_carmen(_log(tmp_path, [flaser(["1_0", 2.0])]))
    with pytest.raises(InputError, match=r"log.txt:1: FLASER: field 'x' is not a number '1_0'"):
        read_carmen(_log(tmp_path, [flaser([1.0, 2.0], pose=("1_0", 0, 0))]))
    with pytest.raises(InputError, match=r"t.tum:1: field 'x' is not a number '1_0'"):
        parse_tum("0 1_0 0 0 0 0 0 1\n", "t.tum")
