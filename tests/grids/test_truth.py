"""Hand-drawn room truth: strict reading, rasterising, and the doorways that follow from it."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from romap.errors import InputError
from romap.grids.truth import (
    FORMAT,
    TruthRoom,
    grown_truth,
    read_room_truth,
    truth_cells,
    truth_doorways,
)
from tests.regions.world import grid_of

SHIPPED = Path(__file__).resolve().parents[2] / "benchmarks" / "truth"


def _doc(regions: object) -> dict:
    return {"format": FORMAT, "version": 1, "regions": regions}


def _write(tmp_path: Path, doc: object) -> Path:
    path = tmp_path / "t.json"
    path.write_text(json.dumps(doc))
    return path


def test_the_shipped_truth_files_read() -> None:
    for name in ("intel", "freiburg-079"):
        rooms = read_room_truth(SHIPPED / f"{name}-rooms.json")
        assert len(rooms) >= 7
        assert {r.kind for r in rooms} <= {"hallway", "room", "hall"}


@pytest.mark.parametrize(("doc", "expected"), [
    ({"format": "other", "version": 1, "regions": []}, "format"),
    (_doc([]), "regions: expected a non-empty list"),
    (_doc([{"name": "a", "kind": "kitchen", "polygon": [[0, 0], [1, 0], [1, 1]]}]),
     "regions[0].kind"),
    (_doc([{"name": "a", "kind": "room", "polygon": [[0, 0], [1, 0]]}]), "regions[0].polygon"),
    (_doc([{"name": "a", "kind": "room", "polygon": [[0, 0], [1, "x"], [1, 1]]}]),
     "regions[0].polygon"),
    (_doc([{"kind": "room", "polygon": [[0, 0], [1, 0], [1, 1]]}]), "regions[0]"),
])
def test_bad_truth_files_name_the_file_and_key(tmp_path: Path, doc: dict, expected: str) -> None:
    path = _write(tmp_path, doc)
    with pytest.raises(InputError, match=r"t\.json") as info:
        read_room_truth(path)
    assert expected in str(info.value)


def test_missing_and_non_json_files(tmp_path: Path) -> None:
    with pytest.raises(InputError, match=r"none\.json: no such file"):  # as every reader says
        read_room_truth(tmp_path / "none.json")
    (tmp_path / "bad.json").write_text("{")
    with pytest.raises(InputError, match="not JSON"):
        read_room_truth(tmp_path / "bad.json")


def test_two_rooms_and_their_door() -> None:
    # two 4 x 4 m rooms, the 0.2 m wall between them open from y = 1.5 to 2.5
    grid = grid_of([(0.0, 0.0, 4.0, 4.0), (4.0, 1.5, 4.2, 2.5), (4.2, 0.0, 8.2, 4.0)],
                   (9.0, 5.0))
    rooms = [TruthRoom("a", "room", np.array([[0, 0], [4, 0], [4, 4], [0, 4]], float)),
             TruthRoom("b", "room", np.array([[4.2, 0], [8.2, 0], [8.2, 4], [4.2, 4]], float))]
    labels = truth_cells(rooms, grid)
    assert set(np.unique(labels[grid.free])) == {-1, 0, 1}  # the door gap is in neither
    assert np.all(labels[~grid.free] == -1)
    grown = grown_truth(labels, grid)
    assert np.all(grown[grid.free] >= 0)
    doors = truth_doorways(labels, grid)
    assert len(doors) == 1
    assert np.hypot(doors[0][0] - 4.1, doors[0][1] - 2.0) < 0.15


@pytest.mark.parametrize(("text", "reason"), [
    # found by the nightly fuzz run: json.loads raised ValueError (an integer of 5,000 digits)
    ('{"format": "romap-room-truth", "version": ' + "7" * 5000 + "}",
     "not JSON: not valid JSON: an integer of 5000 digits"),
    ("[" * 100_000 + "]" * 100_000, "nested too deeply"),  # RecursionError in json.loads
    ('{"format": 1, "format": 2}', "duplicate key 'format'"),
    (b"\xff{}", "not UTF-8 text"),
])
def test_hostile_truth_files_are_one_line_errors(tmp_path: Path, text: str | bytes,
                                                 reason: str) -> None:
    path = tmp_path / "truth.json"
    path.write_bytes(text if isinstance(text, bytes) else text.encode())
    with pytest.raises(InputError, match=reason) as info:
        read_room_truth(path)
    assert str(info.value).startswith(str(path)) and "\n" not in str(info.value)
