"""The paper's segment file format: counts, ids, units, and every bad-input message."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from romap.errors import InputError
from romap.io.paper_format import format_paper_map, parse_paper_map, read_paper_map
from romap.labels import Label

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
