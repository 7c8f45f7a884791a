"""Regions in map.json (version 2): round trip, version 1 still read, bad regions refused."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from romap.errors import InputError
from romap.io.json_format import (
    format_json_map,
    parse_json_map,
    read_json_doorways,
    read_json_map,
    write_json_map,
)
from romap.regions import find_regions
from tests.regions.world import corridor_and_room


def _regions_map():
    grid, seg_map, path = corridor_and_room()
    return find_regions(grid, seg_map, path).seg_map


def test_round_trip(tmp_path: Path) -> None:
    seg_map = _regions_map()
    write_json_map(seg_map, tmp_path / "m.json")
    back = read_json_map(tmp_path / "m.json")
    np.testing.assert_array_equal(back.regions, seg_map.regions)
    np.testing.assert_array_equal(back.wall_groups, seg_map.wall_groups)
    assert sorted(back.region_table) == sorted(seg_map.region_table)
    for rid, region in seg_map.region_table.items():
        got = back.region_table[rid]
        assert (got.kind, got.hallway) == (region.kind, region.hallway)
        np.testing.assert_array_equal(got.outline, region.outline)
        assert got.wall_lines == region.wall_lines
    doc = json.loads(format_json_map(seg_map))
    assert doc["version"] == 3
    assert doc["hallways"][0]["outline"] == doc["regions"][0]["outline"]


def test_version_1_still_read() -> None:
    text = json.dumps({"format": "romap-map", "version": 1, "hallways": [
        {"id": 0, "origin": [0, 1], "axis": [1, 0], "width": 2}], "segments": [
        {"id": "a", "start": [0, 0], "end": [3, 0], "hallway": 0, "side": "right"}]})
    seg_map = parse_json_map(text, "old.json")
    assert seg_map.regions is None and seg_map.region_table == {}
    assert seg_map.hallways.tolist() == [0]
    with pytest.raises(InputError, match="unknown key 'region'"):
        parse_json_map(text.replace('"side": "right"', '"side": "right", "region": 0'),
                       "old.json")


def _bad(doc: dict, change) -> str:
    change(doc)
    with pytest.raises(InputError) as info:
        parse_json_map(json.dumps(doc), "m.json")
    return str(info.value)


@pytest.mark.parametrize(("change", "message"), [
    (lambda d: d["regions"][1].update(kind="garage"), "regions[1].kind must be one of"),
    (lambda d: d["regions"][1].update(outline=[[0, 0], [1, 1]]), "needs at least 3 points"),
    (lambda d: d["regions"][1].update(outline=[[0, 0], [1, "x"], [2, 2]]),
     "regions[1].outline must be a list of [x, y] points"),
    (lambda d: d["regions"][0].update(hallway=7), "its hallway 7 is not in \"hallways\""),
    (lambda d: d["regions"][1].update(id=0), "duplicate region id 0"),
    (lambda d: d["segments"][0].update(region=9), "region 9, which is not in \"regions\""),
    (lambda d: d["segments"][5].update(wall_group=8), "wall_group 8 is not a wall line"),
    (lambda d: d["regions"][1].update(colour="red"), "unknown key 'colour' in regions[1]"),
])
def test_bad_regions(change, message: str) -> None:
    doc = json.loads(format_json_map(_regions_map()))
    text = _bad(doc, change)
    assert text.startswith("m.json:") and message in text


# ----- doorways (version 3) ----------------------------------------------------------------
def _found():
    grid, seg_map, path = corridor_and_room()
    return find_regions(grid, seg_map, path)


def test_doorways_round_trip(tmp_path: Path) -> None:
    found = _found()
    assert found.doorways  # the corridor and the room meet at the room's door
    write_json_map(found.seg_map, tmp_path / "m.json", doorways=found.doorways)
    back = read_json_doorways(tmp_path / "m.json")
    want = sorted(found.doorways, key=lambda d: (d.regions, d.centre))
    assert [d["regions"] for d in back] == [d.regions for d in want]
    assert [d["centre"] for d in back] == [d.centre for d in want]
    assert [d["width"] for d in back] == [d.width for d in want]
    doc = json.loads((tmp_path / "m.json").read_text())
    assert set(doc["doorways"][0]) == {"centre", "width", "regions"}


def test_version_2_still_read_without_doorways() -> None:
    doc = json.loads(format_json_map(_regions_map()))
    doc["version"] = 2
    del doc["doorways"]
    seg_map = parse_json_map(json.dumps(doc), "v2.json")
    assert seg_map.region_table
    doc["doorways"] = []
    with pytest.raises(InputError, match="unknown key 'doorways'"):
        parse_json_map(json.dumps(doc), "v2.json")


def _with_doorway(**item) -> dict:
    doc = json.loads(format_json_map(_regions_map()))
    door = {"centre": [10.0, 2.0], "width": 0.9, "regions": [0, 1]}
    door.update(item)
    doc["doorways"] = [{k: v for k, v in door.items() if v is not None}]
    return doc


@pytest.mark.parametrize(("item", "message"), [
    ({"width": 0}, r"doorways\[0\].width must be a number > 0"),
    ({"width": float("nan")}, r"doorways\[0\].width must be a number > 0"),
    ({"centre": [1.0]}, r"doorways\[0\].centre must be \[x, y\]"),
    ({"centre": [1.0, True]}, r"doorways\[0\].centre must be \[x, y\]"),
    ({"regions": [1, 0]}, r"two region ids \[a, b\] with a < b"),
    ({"regions": [0, 0]}, r"two region ids \[a, b\] with a < b"),
    ({"regions": [0, 99]}, "joins region 99, which is not in"),
    ({"width": None}, "missing key 'width' in doorways"),
    ({"colour": "red"}, "unknown key 'colour' in doorways"),
])
def test_bad_doorways_refused(item: dict, message: str) -> None:
    with pytest.raises(InputError, match=message):
        parse_json_map(json.dumps(_with_doorway(**item)), "m.json")
