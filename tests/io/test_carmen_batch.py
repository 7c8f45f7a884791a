"""The chunked parse of FLASER/RLASER/ODOM lines (issue 17 item 7) against the
per-line reader: the same values bit for bit, the same error (file, line, message) for the first
bad line, the same lenient counts, whatever the lines and wherever the chunks are cut."""

from __future__ import annotations

import tempfile
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from romap.errors import InputError
from romap.io import _carmen_batch
from romap.io.carmen import read_carmen
from romap.scan_log import ScanLog
from tests.fuzzing import fuzz
from tests.io.test_carmen import flaser, odom, robotlaser

PLAIN = st.one_of(st.floats(-1e6, 1e6, allow_nan=False).map(repr),
                  st.floats(0.0, 100.0).map(lambda v: f"{v:.3f}"))
NUMBER = st.one_of(  # mostly plain, so that whole chunks take the fast path too
    *[PLAIN] * 12,
    st.sampled_from(["0", "-0", "+1", "1.", ".5", "1e3", "1E-3", "00012", "1e999", "1e-400",
                     "nan", "inf", "-infinity", "1_0", "1.2.3", "1e", "--1", "x", "", "٣",
                     "1" * 70, "0." + "5" * 70]))
SPACE = st.sampled_from([" "] * 60 + ["  ", "\t", "\r", "\x1c", " \x0b"])


@st.composite
def log_text(draw) -> str:
    """A few lines: FLASER/RLASER/ODOM (perhaps odd numbers, spacing, field counts), some
    other lines between them."""
    lines = []
    for _ in range(draw(st.integers(1, 8))):
        kind = draw(st.sampled_from(["FLASER", "RLASER", "ODOM", "ODOM", "ROBOTLASER1",
                                     "other"]))
        if kind == "other":
            lines.append(draw(st.sampled_from(["# c", "PARAM a 1", "", robotlaser([1.0, 2.0]),
                                               "NEFF 1 2"])))
            continue
        if kind == "ODOM":
            fields = ["ODOM"] + [draw(NUMBER) for _ in range(7)]
        elif kind == "ROBOTLASER1":
            n, n_rem = draw(st.integers(1, 4)), draw(st.integers(0, 2))
            ints = st.sampled_from(["0"] * 10 + ["-3", "1", "x", "1.5", "99999999999"])
            fields = [kind, draw(ints)] + [draw(NUMBER) for _ in range(5)] + [draw(ints)]
            fields += [draw(st.sampled_from([str(n)] * 10 + ["0", "x"]))]
            fields += [draw(NUMBER) for _ in range(n)]
            fields += [draw(st.sampled_from([str(n_rem)] * 10 + ["-1", "x"]))]
            fields += [draw(NUMBER) for _ in range(n_rem + 12)]
        else:
            n = draw(st.integers(1, 5))
            count = draw(st.sampled_from([str(n)] * 10 + ["0", "x", str(n + 1)]))
            fields = [kind, count] + [draw(NUMBER) for _ in range(n + 7)]
        fields += draw(st.sampled_from([[], ["host"], ["host", "1.5"], ["h", "1", "extra"]]))
        text = fields[0]
        for token in fields[1:]:
            text += draw(SPACE) + token
        lines.append(text)
    return "\n".join(lines) + draw(st.sampled_from(["", "\n", "\r\n"]))


def _read(path: Path, lenient: bool, fast: bool, monkeypatch: pytest.MonkeyPatch
          ) -> ScanLog | str:
    with monkeypatch.context() as patch:
        patch.setattr(_carmen_batch, "CHUNK_LINES", 2)  # cut chunks everywhere
        if not fast:
            patch.setattr(_carmen_batch, "_fast", lambda *args: False)  # per-line only
        try:
            return read_carmen(path, lenient=lenient)
        except InputError as err:
            return str(err)


def _same(a: ScanLog | str, b: ScanLog | str) -> None:
    assert type(a) is type(b), (a, b)
    if isinstance(a, str):
        assert a == b
        return
    assert isinstance(b, ScanLog)
    for field in ("times", "laser_poses", "robot_poses", "beam_ranges", "beam_angles",
                  "offsets", "max_ranges", "odometry"):
        x, y = getattr(a, field), getattr(b, field)
        assert x.shape == y.shape and x.tobytes() == y.tobytes(), field
    assert a.skipped == b.skipped


@fuzz(0.5)
@given(text=log_text())
def test_chunked_parse_equals_per_line_parse(text: str, monkeypatch: pytest.MonkeyPatch) -> None:
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "log"
        path.write_bytes(text.encode("utf-8"))
        for lenient in (False, True):
            _same(_read(path, lenient, True, monkeypatch), _read(path, lenient, False, monkeypatch))


def test_plain_lines_take_the_fast_path(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    calls: list[bool] = []
    real = _carmen_batch._fast

    def spy(*args: object) -> bool:
        calls.append(real(*args))  # type: ignore[arg-type]
        return calls[-1]

    monkeypatch.setattr(_carmen_batch, "_fast", spy)
    lines = [odom(0.0, 0.0, 0.1, 0.5)] + [flaser([1.0, 2.5, 3.0 + k], t=float(k)) for k in range(5)]
    path = tmp_path / "log"
    path.write_text("\n".join(lines) + "\n")
    log = read_carmen(path)
    assert calls == [True, True] and len(log) == 5
    np.testing.assert_array_equal(log.scan_ranges(3), [1.0, 2.5, 6.0])
    calls.clear()
    path.write_text("\n".join([*lines, robotlaser([1.0, 2.0, 3.0]), robotlaser([4.0, 5.0])]))
    robot = read_carmen(path)  # ROBOTLASER1 is preferred to FLASER for laser 1
    assert sorted(calls) == [True, True] and robot.widths.tolist() == [3, 2]
    with monkeypatch.context() as patch:
        patch.setattr(_carmen_batch, "_fast", lambda *args: False)
        _same(robot, read_carmen(path))


def test_a_long_odometry_number_is_refused_as_line_by_line(tmp_path: Path) -> None:
    """Found by the property above: the fast path once skipped ODOM's first field."""
    path = tmp_path / "log"
    path.write_text(flaser([1.0], t=1.0) + "\nODOM " + "1" * 70 + " 0 0 0 0 0 0\n")
    with pytest.raises(InputError, match=r"log:2: ODOM: field 'x' is not a number '1111"):
        read_carmen(path)


def test_the_first_bad_line_is_reported_across_chunks(tmp_path: Path,
                                                       monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(_carmen_batch, "CHUNK_LINES", 3)
    lines = [flaser([1.0], t=1.0), odom(0, 0, 0, 1.0), "ODOM 1 2 x 4 5 6 7",
             flaser([1.0], t=2.0), flaser([1.0, "y"], t=3.0), flaser([1.0], t=4.0)]
    path = tmp_path / "log"
    path.write_text("\n".join(lines) + "\n")
    with pytest.raises(InputError, match=r"log:3: ODOM: field 'theta' is not a number 'x'"):
        read_carmen(path)
    assert read_carmen(path, lenient=True).skipped == {"ODOM:malformed": 1, "FLASER:malformed": 1}
