"""Fuzzing the CARMEN reader: whatever the bytes, only InputError may escape."""

from __future__ import annotations

import bz2
import gzip

import numpy as np
from hypothesis import given
from hypothesis import strategies as st

from romap.errors import InputError
from romap.io.carmen import read_carmen
from romap.scan_log import ScanLog
from tests.fuzzing import fuzz, scratch_file
from tests.io.test_carmen import flaser, odom, rawlaser, robotlaser

TEMPLATES = [
    flaser([1.0, 2.5, 81.91, 3.0]),
    flaser([1.0, 2.0], name="RLASER"),
    robotlaser([1.0, 2.0, 3.0]),
    robotlaser([1.0, 2.0], k=2),
    rawlaser([1.0, 2.0, 3.0], t=0.5),
    odom(0.0, 0.0, 0.1, 0.0),
    odom(1.0, 0.5, 0.2, 1.0),
    "PARAM robot_frontlaser_offset 0.2 host 0",
    "# comment",
]
FUZZ = fuzz(0.8)
TOKENS = st.sampled_from(["", "x", "nan", "-inf", "1e999", "-1", "0", "7", "99999999", "1.5",
                          "FLASER", "ODOM", "\x00", "\xff", "1_0", "#"])


def _check(data: bytes, name: str = "log") -> None:
    """Read ``data`` strictly and leniently: a ScanLog or an InputError, nothing else."""
    path = scratch_file(name)
    path.write_bytes(data)
    for lenient in (False, True):
        try:
            log = read_carmen(path, lenient=lenient)
        except InputError as err:
            assert "\n" not in str(err)
            continue
        assert isinstance(log, ScanLog) and len(log) > 0
        assert log.beam_ranges.shape == log.beam_angles.shape == (log.offsets[-1],)
        finite = log.beam_ranges[np.isfinite(log.beam_ranges)]
        assert np.all(finite > 0)


@st.composite
def mutated_line(draw, lines=TEMPLATES):
    tokens = draw(st.sampled_from(lines)).split(" ")
    for _ in range(draw(st.integers(0, 3))):
        op = draw(st.sampled_from(["replace", "delete", "insert", "truncate"]))
        i = draw(st.integers(0, max(len(tokens) - 1, 0)))
        if op == "replace" and tokens:
            tokens[i] = draw(TOKENS)
        elif op == "delete" and tokens:
            del tokens[i]
        elif op == "insert":
            tokens.insert(i, draw(TOKENS))
        else:
            tokens = tokens[:i]
    text = " ".join(tokens)
    cut = draw(st.integers(0, len(text)))
    return text[:cut] if draw(st.booleans()) else text


@FUZZ
@given(st.lists(st.one_of(mutated_line(), st.sampled_from(TEMPLATES)), min_size=0, max_size=6),
       st.sampled_from(["plain", "gzip", "bz2"]))
def test_mutated_lines(lines, compression):
    data = ("\n".join(lines)).encode("utf-8", "surrogatepass")
    if compression == "gzip":
        data = gzip.compress(data)
    elif compression == "bz2":
        data = bz2.compress(data)
    _check(data)


@FUZZ
@given(st.binary(max_size=400), st.booleans())
def test_arbitrary_bytes(data, zipped):
    _check(gzip.compress(data) if zipped else data)


@FUZZ
@given(st.binary(min_size=0, max_size=200), st.sampled_from([b"\x1f\x8b", b"BZh", b"\xfd7zXZ"]))
def test_garbage_behind_compression_magic(data, magic):
    _check(magic + data)


@FUZZ
@given(st.integers(0, 10_000), st.binary(max_size=8))
def test_truncated_and_corrupted_gzip(cut, junk):
    data = gzip.compress(("\n".join(TEMPLATES * 20)).encode())
    cut = cut % len(data)
    _check(data[:cut] + junk + data[cut + len(junk):])


def test_mutated_real_lines(logs_dir):
    """Mutations of the first laser lines of each real message layout in the shared logs."""
    real: list[str] = []
    for name, types in [("raw/csail-oldcarmen.log.gz", ("ROBOTLASER1", "RAWLASER1", "FLASER")),
                        ("corrected/intel-corrected.log.gz", ("FLASER", "ODOM"))]:
        wanted = set(types)
        with gzip.open(logs_dir / name, "rt") as handle:
            for line in handle:
                kind = line.split(" ", 1)[0]
                if kind in wanted:
                    real.append(line.strip())
                    wanted.discard(kind)
                if not wanted:
                    break
    assert len(real) == 5

    @FUZZ
    @given(st.lists(mutated_line(real), min_size=1, max_size=3))
    def run(lines):
        _check("\n".join(lines).encode("utf-8", "surrogatepass"))

    run()
