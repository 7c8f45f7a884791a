"""Door lists: which segments, centre, width, normal into the hallway, confidence, files."""

from __future__ import annotations

import csv
import json

import numpy as np
import pytest

from romap.errors import InputError
from romap.export.doors import find_doors, write_doors
from tests.export.maps import small_hallway


def test_predicted_doors_with_normals_into_the_hallway() -> None:
    doors = find_doors(small_hallway())
    assert [d.id for d in doors] == ["L0_1", "L0_4", "L0_6"]
    left, right = doors[0], doors[1]
    assert left.centre == pytest.approx((2.45, 1.1))
    assert left.width == pytest.approx(0.9)
    assert left.normal == pytest.approx((0.0, -1.0))  # left wall: into the hallway is -y
    assert right.normal == pytest.approx((0.0, 1.0))
    assert left.confidence == pytest.approx(0.8)
    assert left.hallway == 0 and left.region is None


def test_true_doors_have_no_confidence() -> None:
    doors = find_doors(small_hallway(), truth=True)
    assert [d.id for d in doors] == ["L0_1", "L0_4"]
    assert all(d.confidence is None for d in doors)


def test_without_frame_the_normal_is_the_left_turn() -> None:
    seg_map = small_hallway()
    seg_map.frames = {}
    door = find_doors(seg_map)[0]
    assert door.normal == pytest.approx((0.0, 1.0))
    assert np.hypot(*door.normal) == pytest.approx(1.0)


def test_json_and_csv_files(tmp_path) -> None:
    doors = find_doors(small_hallway())
    write_doors(doors, tmp_path / "d.json", source="x.json")
    doc = json.loads((tmp_path / "d.json").read_text())
    assert doc["format"] == "romap-doors" and doc["units"] == "m"
    assert [d["id"] for d in doc["doors"]] == ["L0_1", "L0_4", "L0_6"]
    write_doors(doors, tmp_path / "d.csv")
    rows = list(csv.DictReader((tmp_path / "d.csv").open()))
    assert float(rows[0]["width"]) == pytest.approx(0.9)
    assert rows[0]["region"] == ""
    with pytest.raises(InputError, match=r"expected \.json or \.csv"):
        write_doors(doors, tmp_path / "d.txt")
