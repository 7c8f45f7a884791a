"""Whatever romap writes, romap reads: a property over generated maps, for every map format.

For any map (ids with any characters, coordinates of any size, hallways, sides, labels,
marginals with unlabelled rows), writing it either fails with one :class:`InputError` line
naming the file, writing nothing, or writes a file the reader of that format takes back with
the same content.
"""

from __future__ import annotations

import tempfile
from pathlib import Path

import numpy as np
from hypothesis import given
from hypothesis import strategies as st

from romap.errors import InputError
from romap.io.formats import read_map, write_map
from romap.segment_map import LEFT, NO_SIDE, RIGHT, SegmentMap
from tests.fuzzing import fuzz

COORD = st.one_of(st.floats(-10.0, 10.0), st.floats(allow_nan=False, allow_infinity=False),
                  st.sampled_from([1e9, -1e9, 1.0000001e9, 5e-324, 0.0]))
ID = st.one_of(st.from_regex(r"[A-Za-z0-9_\-]{1,6}", fullmatch=True), st.text(max_size=5))


@st.composite
def segment_maps(draw: st.DrawFn) -> SegmentMap:
    n = draw(st.integers(0, 6))
    starts = np.array([[draw(COORD), draw(COORD)] for _ in range(n)]).reshape(-1, 2)
    with np.errstate(over="ignore"):  # an overflow to infinity is one more hostile input
        ends = starts + np.array([[draw(COORD), draw(COORD)] for _ in range(n)]).reshape(-1, 2)
    seg_map = SegmentMap.from_arrays(
        starts, ends, ids=[draw(ID) for _ in range(n)],
        hallways=[draw(st.integers(-1, 3)) for _ in range(n)],
        sides=[draw(st.sampled_from([LEFT, RIGHT, NO_SIDE])) for _ in range(n)],
        true_labels=[draw(st.integers(-1, 2)) for _ in range(n)],
        source=draw(st.text(max_size=5)))
    seg_map.labels = np.array([draw(st.integers(-1, 2)) for _ in range(n)], dtype=np.int8)
    if n and draw(st.booleans()):
        raw = np.array([[draw(st.floats(0.01, 1.0)) for _ in range(3)] for _ in range(n)])
        marginals = raw / raw.sum(axis=1, keepdims=True)
        marginals[seg_map.labels < 0] = np.nan  # unlabelled: null marginals
        seg_map.marginals = marginals
    return seg_map


def _same_content(written: SegmentMap, back: SegmentMap, kind: str) -> None:
    assert len(back) == len(written)
    np.testing.assert_array_equal(back.hallways, written.hallways)
    if kind == ".map":  # coordinates in units of the scale, 10 significant digits
        np.testing.assert_allclose(back.starts, written.starts, rtol=1e-9, atol=1e-300)
        np.testing.assert_array_equal(back.true_labels, written.true_labels)
        return
    assert back.ids == written.ids
    np.testing.assert_array_equal(back.starts, written.starts)
    np.testing.assert_array_equal(back.ends, written.ends)
    np.testing.assert_array_equal(back.labels, written.labels)
    np.testing.assert_array_equal(back.true_labels, written.true_labels)
    sided = written.sides != NO_SIDE  # a missing side is estimated again by the reader
    np.testing.assert_array_equal(back.sides[sided], written.sides[sided])
    expected = written.marginals
    if expected is not None and np.isnan(expected).all():
        expected = None  # null for every segment: a map without marginals
    assert (back.marginals is None) == (expected is None)
    if expected is not None:
        np.testing.assert_array_equal(back.marginals, expected)


@fuzz()
@given(seg_map=segment_maps(), kind=st.sampled_from([".json", ".csv", ".map"]))
def test_whatever_romap_writes_romap_reads(seg_map: SegmentMap, kind: str) -> None:
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / f"m{kind}"
        try:
            write_map(seg_map, path)
        except InputError as err:
            assert str(err).startswith(f"{path}: ") and "\n" not in str(err)
            assert not list(Path(folder).iterdir()), "a refused write leaves nothing"
            return
        back = read_map(path)  # must not raise: romap reads what it wrote
        _same_content(seg_map, back, kind)


def test_an_empty_map_round_trips_in_json_and_csv(tmp_path: Path) -> None:
    empty = SegmentMap.from_arrays(np.zeros((0, 2)), np.zeros((0, 2)))
    for kind in (".json", ".csv"):
        write_map(empty, tmp_path / f"e{kind}")
        assert len(read_map(tmp_path / f"e{kind}")) == 0
    try:
        write_map(empty, tmp_path / "e.map")
    except InputError as err:
        assert "a .map file needs at least one" in str(err)
    assert not (tmp_path / "e.map").exists()
