"""The paper's segment file format: counts, ids, units, and every bad-input message."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from romap.errors import InputError, RomapError
from romap.io.formats import read_map, write_map
from romap.io.paper_format import (
    format_paper_map,
    paper_name,
    parse_paper_map,
    read_paper_map,
    write_paper_map,
)
from romap.labels import Label
from romap.segment_map import SegmentMap
from tests.io.random_maps import random_map

EXPECTED_COUNTS = {  # env: (segments, W, D, O, hallways), from the data's SOURCE.md
    "a": (63, 30, 19, 14, 2),
    "l": (194, 96, 55, 43, 3),
    "n": (46, 23, 8, 15, 2),
    "u": (71, 37, 28, 6, 2),
}


@pytest.mark.parametrize("env", sorted(EXPECTED_COUNTS))
def test_shared_maps_have_the_published_counts(segments_dir: Path, env: str) -> None:
    seg_map = read_paper_map(segments_dir / f"{env}.map")
    n, w, d, o, halls = EXPECTED_COUNTS[env]
    assert len(seg_map) == n
    counts = np.bincount(seg_map.true_labels, minlength=3)
    assert tuple(counts) == (w, d, o)
    assert len(seg_map.hallway_ids) == halls


def test_ids_hallways_and_scale_kept() -> None:
    text = "L1_0:  (-1.662,0.0029) -- (-1.3061,0.0039) W\nL0_7:  (0,0) -- (0.085,0) D\n"
    seg_map = parse_paper_map(text, "x.map")
    assert seg_map.ids == ["L1_0", "L0_7"]
    assert list(seg_map.hallways) == [1, 0]
    assert seg_map.true_labels[1] == Label.DOOR
    np.testing.assert_allclose(seg_map.lengths[1], 0.85)
    assert parse_paper_map(text, "x.map", scale=1.0).lengths[1] == pytest.approx(0.085)


def test_round_trip_text() -> None:
    text = "L1_0:  (-1.662,0.0029) -- (-1.3061,0.0039) W\nL0_7:  (0,0) -- (0.085,0) O\n"
    again = parse_paper_map(format_paper_map(parse_paper_map(text)))
    assert again.ids == ["L1_0", "L0_7"]
    np.testing.assert_allclose(again.starts, parse_paper_map(text).starts)


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("", "m.map: no segments in file (empty or only comments)"),
        ("L0_0: (0,0) -- (1,1) W\nL0_1 (0,0) (1,1) W\n",
         "m.map:2: malformed segment line 'L0_1 (0,0) (1,1) W', expected "
         "'L<h>_<i>:  (x1,y1) -- (x2,y2) T'"),
        ("L0_0: (0,nan) -- (1,1) W\n", "m.map:1: segment 'L0_0' has a non-finite coordinate"),
        ("L0_0: (0,inf) -- (1,1) W\n", "m.map:1: segment 'L0_0' has a non-finite coordinate"),
        ("L0_0: (1,1) -- (1,1) W\n", "m.map:1: segment 'L0_0' has zero length"),
        ("L0_0: (1e308,0) -- (1,1) W\n", "m.map:1: segment 'L0_0' has a coordinate beyond 1e9 m"),
        ("L99999999999999999999_0: (0,0) -- (1,1) W\n",
         "m.map:1: segment 'L99999999999999999999_0' has hallway number out of range"),
        ("L0_0: (0,0) -- (1,1) X\n",
         "m.map:1: segment 'L0_0' has unknown label 'X', expected W, D or O"),
        ("L0_0: (0,0) -- (1,1) W\n\nL0_0: (0,0) -- (2,1) D\n",
         "m.map:3: duplicate segment id 'L0_0' (first on line 1)"),
    ],
)
def test_bad_input_messages(text: str, message: str) -> None:
    with pytest.raises(InputError) as info:
        parse_paper_map(text, "m.map")
    assert str(info.value) == message


def test_missing_and_binary_files(tmp_path: Path) -> None:
    with pytest.raises(InputError, match="no such file"):
        read_paper_map(tmp_path / "nope.map")
    bad = tmp_path / "bin.map"
    bad.write_bytes(b"L0_0: (0,0) -- (1,1) W\n\xff\xfe")
    with pytest.raises(InputError, match=r"bin.map:2: not UTF-8 text"):
        read_paper_map(bad)


def _one_hallway_map(ids: list[str], hallways: list[int]) -> SegmentMap:
    n = len(ids)
    starts = np.column_stack([np.arange(n, dtype=float), np.zeros(n)])
    return SegmentMap.from_arrays(starts, starts + np.array([0.5, 0.0]), ids=ids,
                                  hallways=np.asarray(hallways))


def test_names_carry_the_hallway() -> None:
    seg_map = _one_hallway_map(["s0", "L2_s1", "L0_5", "l1_x", "5"], [2, 2, 1, 1, 0])
    again = parse_paper_map(format_paper_map(seg_map), "m.map")
    assert again.ids == ["L2_s0", "L2_s1", "L1_L0_5", "l1_x", "L0_5"]
    assert list(again.hallways) == [2, 2, 1, 1, 0]
    # a second round trip changes nothing
    assert parse_paper_map(format_paper_map(again)).ids == again.ids


@pytest.mark.parametrize(
    ("ids", "hallways", "message"),
    [(["a", "b", "c"], [0, -1, -1],
      "m.map: 2 segments have no hallway; the .map format needs one (write .json instead)"),
     (["a"], [-1], "m.map: 1 segment has no hallway; the .map format needs one (write .json "
      "instead)"),
     (["a b"], [0], "m.map: segment id 'a b' cannot be written to a .map file: ids there must "
      "be non-empty, without whitespace or ':'"),
     (["a:b"], [0], "m.map: segment id 'a:b' cannot be written to a .map file: ids there must "
      "be non-empty, without whitespace or ':'"),
     (["5", "L0_5"], [0, 0], "m.map: segments '5' and 'L0_5' would both be named 'L0_5' in the "
      ".map file")],
)
def test_what_the_format_cannot_hold(tmp_path: Path, ids: list[str], hallways: list[int],
                                     message: str) -> None:
    with pytest.raises(InputError) as info:
        write_paper_map(_one_hallway_map(ids, hallways), tmp_path / "m.map")
    assert str(info.value) == f"{tmp_path}/{message}"
    assert not (tmp_path / "m.map").exists()


def test_too_short_to_write() -> None:
    seg_map = SegmentMap.from_arrays(np.array([[1.0, 0.0]]), np.array([[1.0 + 1e-12, 0.0]]),
                                     ids=["a"], hallways=np.array([0]))
    with pytest.raises(InputError) as info:
        format_paper_map(seg_map, path="m.map")
    assert str(info.value) == ("m.map: segment 'a' is too short for the .map format (its ends "
                               "agree to 10 significant digits)")


GOOD_IDS = st.text(st.sampled_from(list("Ll0123_s-/é5")), min_size=1, max_size=6)
ANY_IDS = st.text(st.sampled_from(list("Ll0123_s-/é5 :\t")), min_size=0, max_size=6)


def _write_and_reread(seg_map: SegmentMap, path: Path) -> bool:
    """True if ``.map`` writing worked and kept hallways (names as :func:`paper_name`); False if
    it refused with a one-line RomapError and left no file."""
    try:
        write_map(seg_map, path)
    except RomapError as err:
        assert "\n" not in str(err)
        assert not path.exists()
        return False
    again = read_map(path)
    assert again.ids == [paper_name(i, int(h)) for i, h in zip(seg_map.ids, seg_map.hallways,
                                                                 strict=True)]
    np.testing.assert_array_equal(again.hallways, seg_map.hallways)
    np.testing.assert_array_equal(again.true_labels, seg_map.true_labels)
    write_map(again, path)
    assert read_map(path).ids == again.ids  # stable from the second round on
    return True


@settings(max_examples=40, deadline=None)
@given(ids=st.lists(ANY_IDS, min_size=1, max_size=5, unique=True),
       hallways=st.lists(st.integers(-1, 3), min_size=5, max_size=5), seed=st.integers(0, 9))
def test_write_map_round_trips_hallways_or_refuses(tmp_path_factory: pytest.TempPathFactory,
                                                   ids: list[str], hallways: list[int],
                                                   seed: int) -> None:
    seg_map = random_map(seed, n=len(ids))
    seg_map.ids = ids
    seg_map.hallways = np.asarray(hallways[: len(ids)])
    _write_and_reread(seg_map, tmp_path_factory.mktemp("w") / "x.map")


@settings(max_examples=40, deadline=None)
@given(ids=st.lists(GOOD_IDS, min_size=1, max_size=5, unique=True),
       hallways=st.lists(st.integers(0, 3), min_size=5, max_size=5), seed=st.integers(0, 9))
def test_writable_maps_round_trip(tmp_path_factory: pytest.TempPathFactory, ids: list[str],
                                  hallways: list[int], seed: int) -> None:
    seg_map = random_map(seed, n=len(ids))
    seg_map.ids = ids
    seg_map.hallways = np.asarray(hallways[: len(ids)])
    names = [paper_name(i, h) for i, h in zip(ids, hallways, strict=False)]
    written = _write_and_reread(seg_map, tmp_path_factory.mktemp("w") / "x.map")
    assert written == (len(set(names)) == len(names))  # refused only for a clash of names
