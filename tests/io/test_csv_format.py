"""The CSV table: exact round trips and an exact message for every kind of bad input."""

from __future__ import annotations

from pathlib import Path

import pytest

from romap.errors import InputError
from romap.io.csv_format import format_csv_map, parse_csv_map, read_csv_map, write_csv_map
from romap.io.paper_format import read_paper_map
from romap.segment_map import LEFT, NO_SIDE, RIGHT
from tests.io.random_maps import assert_same_map, random_map

HEADER = "id,x1,y1,x2,y2,hallway,side,length,true_label,label,p_wall,p_door,p_other\n"


@pytest.mark.parametrize("env", ["a", "l", "n", "u"])
def test_shared_maps_round_trip_exactly(segments_dir: Path, tmp_path: Path, env: str) -> None:
    seg_map = read_paper_map(segments_dir / f"{env}.map")
    write_csv_map(seg_map, tmp_path / "m.csv")
    # frames are re-estimated from the same geometry, so they come out identical too
    assert_same_map(seg_map, read_csv_map(tmp_path / "m.csv"))
    assert [p.name for p in tmp_path.iterdir()] == ["m.csv"]


@pytest.mark.parametrize("seed", range(6))
def test_random_maps_round_trip_exactly(seed: int) -> None:
    seg_map = random_map(seed, optional=seed % 2 == 1)
    assert_same_map(seg_map, parse_csv_map(format_csv_map(seg_map), "r.csv"))


def test_minimal_columns_in_any_order() -> None:
    seg_map = parse_csv_map("y1,x1,id,x2,y2\n0,0,a,3,4\n\n", "m.csv")
    assert seg_map.ids == ["a"]
    assert seg_map.lengths[0] == 5.0
    assert seg_map.hallway_ids == []


def test_header_lists_the_documented_columns() -> None:
    header = format_csv_map(random_map(0, n=2)).splitlines()[0]
    assert header == HEADER.strip() + ",support,scan_support"


ROW = "s1,0,0,1,0,0,left,1.0,W,D,0.2,0.5,0.3"

BAD = [
    ("", "m.csv: no segments in file (empty)"),
    ("id,x1,y1,x2\ns,0,0,1\n", "m.csv:1: missing column 'y2' in the header"),
    ("id,x1,y1,x2,y2,colour\n", "m.csv:1: unknown column 'colour', expected some of id, x1, "
     "y1, x2, y2, hallway, side, length, true_label, label, p_wall, p_door, p_other, support, "
     "scan_support"),
    ("id,x1,y1,x2,y2,x1\n", "m.csv:1: duplicate column 'x1'"),
    ("id,x1,y1,x2,y2,p_wall\n", "m.csv:1: give all of p_wall, p_door, p_other or none of them"),
    (HEADER + ROW + ",7\n", "m.csv:2: row has 14 cells, the header has 13"),
    (HEADER + 's1,"0,0,1,0\n', "m.csv:2: malformed CSV: unexpected end of data"),
    (HEADER + ROW.replace(",0,0,1,", ",0,zero,1,") + "\n",
     "m.csv:2: segment 's1' column y1: 'zero' is not a decimal number"),
    (HEADER + ROW.replace("s1,0,0,1,0", "s1,0,NaN,1,0") + "\n",
     "m.csv:2: segment 's1' has a non-finite coordinate"),
    (HEADER + ROW.replace("s1,0,0,1,0", "s1,0,0,inf,0") + "\n",
     "m.csv:2: segment 's1' has a non-finite coordinate"),
    (HEADER + ROW.replace("s1,0,0,1,0", "s1,0,0,1e300,0") + "\n",
     "m.csv:2: segment 's1' has a coordinate beyond 1e9 m"),
    (HEADER + ROW.replace("s1,0,0,1,0", "s1,1,0,1,0") + "\n",
     "m.csv:2: segment 's1' has zero length"),
    (HEADER + ROW.replace(",W,", ",Q,") + "\n",
     "m.csv:2: segment 's1' has unknown label 'Q', expected W, D, O or none"),
    (HEADER + ROW.replace("left", "top") + "\n",
     "m.csv:2: segment 's1' has unknown side 'top', expected left, right or none"),
    (HEADER + ROW.replace(",0,left", ",x,left") + "\n",
     "m.csv:2: segment 's1' column hallway: 'x' is not an integer"),
    (HEADER + ROW + "\n" + ROW + "\n", "m.csv:3: duplicate segment id 's1' (first on line 2)"),
    (HEADER + ROW.replace("0.2,0.5,0.3", "0.2,0.5,0.4") + "\n",
     "m.csv:2: segment 's1' has marginals summing to 1.1, expected 1"),
    (HEADER + ROW.replace("0.2,0.5,0.3", "0.2,,0.3") + "\n",
     "m.csv:2: segment 's1' has some of p_wall, p_door, p_other empty"),
    (HEADER + ROW + "\n" + ROW.replace("s1", "s2").replace("0.2,0.5,0.3", ",,") + "\n",
     "m.csv:3: segment 's2' lacks marginals but segment 's1' has them; give them for every "
     "segment or for none"),
    (HEADER + ROW.replace(",1.0,", ",2.0,") + "\n",
     "m.csv:2: segment 's1' has length 2.0 but its endpoints are 1.0 apart"),
    (HEADER + ROW.replace("s1", "") + "\n",
     "m.csv:2: segment id '' is not a non-empty printable name without outer spaces"),
]


@pytest.mark.parametrize(("text", "message"), BAD)
def test_bad_input_messages(text: str, message: str) -> None:
    with pytest.raises(InputError) as info:
        parse_csv_map(text, "m.csv")
    assert str(info.value) == message


def test_nul_byte_is_an_input_error() -> None:
    with pytest.raises(InputError, match=r"^m.csv:2: "):
        parse_csv_map(HEADER + "s\x00,0,0,1,0\n", "m.csv")


def test_excel_csv_with_byte_order_mark(tmp_path: Path) -> None:
    path = tmp_path / "excel.csv"
    path.write_bytes("id,x1,y1,x2,y2,hallway\r\na,0,0,1,0,0\r\n".encode("utf-8-sig"))
    seg_map = read_csv_map(path)
    assert seg_map.ids == ["a"]
    assert list(seg_map.hallways) == [0]


def test_hand_written_table_gets_frames_and_only_missing_sides() -> None:
    text = ("id,x1,y1,x2,y2,hallway,side\n"
            "a,0,0,4,0,0,\nb,0,2,4,2,0,\nc,0,0.5,4,0.5,0,left\nd,9,9,9,10,,\n")
    seg_map = parse_csv_map(text, "m.csv")
    assert seg_map.frames[0].width == pytest.approx(2.0)
    # a and b from the frame (centre line y = 1); c keeps the side the file gives; d has none
    assert list(seg_map.sides) == [RIGHT, LEFT, LEFT, NO_SIDE]
