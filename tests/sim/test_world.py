"""World JSON: exact round trip, surfaces of doors, and one-line validation errors."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from romap.errors import InputError
from romap.labels import Label
from romap.sim import generate_world, parse_world, read_world, write_world
from romap.sim.world import Door, World
from romap.sim.world_io import format_world, world_to_dict


@pytest.mark.parametrize("style", ["office", "university", "lab"])
def test_round_trip_is_exact(tmp_path: Path, style: str) -> None:
    world = generate_world(style, seed=3)
    path = tmp_path / "w.json"
    write_world(world, path)
    back = read_world(path)
    assert format_world(back) == path.read_text()
    a, b = world.surfaces(), back.surfaces()
    np.testing.assert_array_equal(a.starts, b.starts)
    np.testing.assert_array_equal(a.ends, b.ends)
    np.testing.assert_array_equal(a.labels, b.labels)
    assert a.ids == b.ids
    np.testing.assert_array_equal(world.trajectory, back.trajectory)
    assert back.style == style and back.seed == 3


def _door(**kw: object) -> Door:
    base: dict[str, object] = {"id": "d", "start": (0.0, 1.0), "end": (1.0, 1.0),
                               "outward": (0.0, 1.0), "depth": 0.2}
    base.update(kw)
    return Door(**base)  # type: ignore[arg-type]


def test_closed_door_is_one_leaf_between_two_jambs() -> None:
    surf = World(doors=[_door()]).surfaces()
    assert surf.parts == ["jamb-start", "jamb-end", "leaves"]
    np.testing.assert_allclose(surf.starts[2], [0.0, 1.2])
    np.testing.assert_allclose(surf.ends[2], [1.0, 1.2])
    assert list(surf.labels) == [Label.OTHER, Label.OTHER, Label.DOOR]


def test_open_leaves_turn_into_the_room() -> None:
    single = World(doors=[_door(open_deg=(90.0,), hinge="end")]).surfaces()
    np.testing.assert_allclose(single.starts[2], [1.0, 1.2])
    np.testing.assert_allclose(single.ends[2], [1.0, 2.2], atol=1e-12)
    double = World(doors=[_door(leaves=2, open_deg=(90.0, 0.0), depth=0.0)]).surfaces()
    assert double.parts == ["leaf-0", "leaf-1"]
    np.testing.assert_allclose(double.ends[0], [0.0, 1.5], atol=1e-12)
    np.testing.assert_allclose(double.ends[1], [0.5, 1.0], atol=1e-12)
    closed = World(doors=[_door(leaves=2, open_deg=(0.0, 0.0))]).surfaces()
    assert closed.parts[-1] == "leaves" and len(closed) == 3


def _doc() -> dict:
    return json.loads(format_world(generate_world("lab", seed=1)))


def _bad(doc: dict, tmp_path: Path) -> str:
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(doc, indent=1))
    with pytest.raises(InputError) as info:
        read_world(path)
    message = str(info.value)
    assert "\n" not in message and message.startswith(str(path))
    return message


def test_errors_name_the_file_and_the_problem(tmp_path: Path) -> None:
    doc = _doc()
    assert _bad({**doc, "version": 2}, tmp_path).endswith(
        "unsupported romap world version 2, this romap reads version 1")
    assert "not a romap world file" in _bad({"walls": []}, tmp_path)
    d = _doc()
    d["walls"][1]["points"][0][0] = "x"
    where = f"walls[1] '{d['walls'][1]['id']}'.points[0]"
    assert f"{where}: expected a number, got 'x'" in _bad(d, tmp_path)
    d = _doc()
    d["doors"][0]["leaves"] = 3
    assert "leaves: expected 1 or 2, got 3" in _bad(d, tmp_path)
    d = _doc()
    d["doors"][0]["open_deg"] = [0, 0, 0]
    assert "open_deg: expected a list of" in _bad(d, tmp_path)
    d = _doc()
    d["walls"][2]["id"] = d["walls"][0]["id"]
    assert "duplicate id" in _bad(d, tmp_path)
    d = _doc()
    d["walls"][0]["label"] = "X"
    assert "unknown label 'X', expected W, D or O" in _bad(d, tmp_path)
    d = _doc()
    d["walls"][0]["points"][1] = d["walls"][0]["points"][0]
    assert "zero-length piece" in _bad(d, tmp_path)
    d = _doc()
    d["clutter"][0]["polygon"] = [[0, 0], [1, 1], [2, 2]]
    assert "has zero area" in _bad(d, tmp_path)
    d = _doc()
    d["trajectory"][3][0] = d["trajectory"][2][0]
    assert "trajectory[3]: times must increase" in _bad(d, tmp_path)
    d = _doc()
    del d["doors"][0]["depth"]
    assert "missing key 'depth'" in _bad(d, tmp_path)
    d = _doc()
    d["hallways"][0]["axis"] = [2.0, 0.0]
    assert "must be a unit vector" in _bad(d, tmp_path)


def test_bad_json_names_the_line(tmp_path: Path) -> None:
    path = tmp_path / "bad.json"
    path.write_text('{\n "format": "romap-world",\n "version": 1,,\n}')
    with pytest.raises(InputError, match=r"bad.json:3: invalid JSON"):
        read_world(path)


def test_minimal_world_defaults() -> None:
    text = json.dumps({"format": "romap-world", "version": 1,
                       "walls": [{"id": "w", "points": [[0, 0], [3, 0]]}]})
    world = parse_world(text)
    assert world.walls[0].label == Label.WALL and len(world.trajectory) == 0
    assert world_to_dict(world)["walls"][0]["side"] is None


_JSON = st.recursive(st.none() | st.booleans() | st.integers(-3, 3) | st.floats()
                     | st.text(max_size=3), lambda inner: st.lists(inner, max_size=3)
                     | st.dictionaries(st.text(max_size=3), inner, max_size=3), max_leaves=6)


@settings(max_examples=150, deadline=None)
@given(st.data())
def test_any_mutation_gives_a_world_or_an_input_error(data: st.DataObject) -> None:
    doc = json.loads(format_world(generate_world("lab", seed=0, hallway_length=(8.0, 8.0))))
    node: object = doc
    # walk down a random path and replace what is there with arbitrary JSON
    for _ in range(data.draw(st.integers(1, 4))):
        if isinstance(node, dict) and node:
            key = data.draw(st.sampled_from(sorted(node)))
        elif isinstance(node, list) and node:
            key = data.draw(st.integers(0, len(node) - 1))
        else:
            break
        parent, node = node, node[key]  # type: ignore[index]
    parent[key] = data.draw(_JSON)  # type: ignore[index]
    try:
        world = parse_world(json.dumps(doc), "fuzz.json")
    except InputError as err:
        assert str(err).startswith("fuzz.json") and "\n" not in str(err)
    else:
        world.surfaces()
