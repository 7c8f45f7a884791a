"""The strict world reader: hostile text, unknown keys, line numbers and cross-references."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st

from romap.errors import InputError
from romap.sim import generate_world, parse_world
from romap.sim.world_io import format_world


def _doc() -> dict:
    return json.loads(format_world(generate_world("lab", seed=1, hallway_length=(8.0, 8.0))))


def _error(text: str) -> str:
    with pytest.raises(InputError) as info:
        parse_world(text, "w.json")
    message = str(info.value)
    assert message.startswith("w.json") and "\n" not in message
    return message


def _line_of(text: str, needle: str) -> int:
    """1-based line of the first line holding ``needle``."""
    return next(k for k, line in enumerate(text.splitlines(), 1) if needle in line)


@pytest.mark.parametrize(("value", "message"), [
    (10**400, "invalid JSON: an integer of 401 digits (at most 100)"),
    (10**20, "must be at most 1e+09 in magnitude"),
    (1e300, "must be at most 1e+09 in magnitude"),
])
def test_huge_coordinates_are_input_errors(value: int | float, message: str) -> None:
    doc = _doc()
    doc["walls"][0]["points"][0][0] = value
    assert message in _error(json.dumps(doc))


@pytest.mark.parametrize("text", [
    "[" * 100_000 + "]" * 100_000,  # RecursionError in a plain recursive decoder
    '{"format": "romap-world", "version": 1, "seed": ' + "7" * 5000 + "}",  # int too long
    '{"format": "romap-world", "version": 1, "walls": [' + "[" * 50_000 + "]" * 50_000 + "]}",
    "NaN", "", "\ufeff{}",
])
def test_hostile_text_is_an_input_error(text: str) -> None:
    _error(text)


def test_unknown_keys_are_rejected_with_their_line() -> None:
    doc = _doc()
    doc["door"] = doc.pop("doors")  # a typo must not simulate a world without doors
    message = _error(json.dumps(doc, indent=1))
    assert message.startswith("w.json:1: ") and "unknown key 'door' in the world object" in message
    doc = _doc()
    doc["walls"][2]["lable"] = "D"
    text = json.dumps(doc, indent=1)
    message = _error(text)
    ident = doc["walls"][2]["id"]
    line = _line_of(text, f'"id": "{ident}"') - 1  # the object's "{" is the line above its id
    assert message.startswith(f"w.json:{line}: walls[2]: unknown key 'lable' in wall")


def test_errors_give_the_line_of_the_object() -> None:
    doc = _doc()
    doc["doors"][1]["leaves"] = 3
    text = json.dumps(doc, indent=1)
    line = _line_of(text, f'"id": "{doc["doors"][1]["id"]}"') - 1
    message = _error(text)
    assert message == (f"w.json:{line}: doors[1] '{doc['doors'][1]['id']}'.leaves: "
                       "expected 1 or 2, got 3")


@pytest.mark.parametrize(("change", "message"), [
    (lambda d: d["hallways"][0].update(width=0), "hallways[0].width: must be positive, got 0.0"),
    (lambda d: d["hallways"][0].update(length=-1), "hallways[0].length: must be positive"),
    (lambda d: d["hallways"].append(dict(d["hallways"][0])),
     "hallways[1].id: duplicate hallway id 0"),
    (lambda d: d["walls"][0].update(hallway=3),
     "wall in hallway 3, which \"hallways\" does not define"),
    (lambda d: d["doors"][0].update(hallway=1),
     "door in hallway 1, which \"hallways\" does not define"),
    (lambda d: d["walls"][0].update(hallway=-1), "expected an integer in [0, "),
    (lambda d: d.update(units="cm"), "unsupported units 'cm'"),
    (lambda d: d.update(name=5), "name: expected a string, got 5"),
    (lambda d: d.update(version=1.0), "unsupported romap world version 1.0"),
    (lambda d: d["hallways"][0].pop("length"), "hallways[0]: missing key 'length'"),
    (lambda d: d["doors"][0].update(leaves=True), "leaves: expected 1 or 2, got True"),
])
def test_meaning_is_checked(change: object, message: str) -> None:
    doc = _doc()
    change(doc)  # type: ignore[operator]
    assert message in _error(json.dumps(doc, indent=1))


def test_duplicate_keys_name_their_line() -> None:
    text = '{\n "format": "romap-world",\n "version": 1,\n "walls": [\n  {"id": "a", "id": "b"}]}'
    assert _error(text) == "w.json:5: duplicate key 'id' in object"


_SMALL = json.dumps({
    "format": "romap-world", "version": 1, "name": "t", "seed": 0,
    "hallways": [{"id": 0, "origin": [0, 0], "axis": [1, 0], "width": 2, "length": 4}],
    "walls": [{"id": "w", "points": [[0, 1], [4, 1]], "label": "W", "hallway": 0,
               "side": "left"}],
    "doors": [{"id": "d", "start": [1, -1], "end": [2, -1], "outward": [0, -1], "depth": 0.1,
               "leaves": 2, "open_deg": [10, 0], "hinge": "end", "hallway": 0, "side": "right"}],
    "clutter": [{"id": "c", "kind": "box", "polygon": [[3, 0], [3.5, 0], [3.5, 0.5]]}],
    "trajectory": [[0, 0.5, 0, 0], [1, 3.5, 0, 0.1]]}, indent=1)
_PIECES = st.sampled_from([
    *'{}[],:"-.eE0123456789 \n', "null", "true", "1e999", "NaN", "7" * 400, "9" * 4400,
    "[" * 3000, '"x"', "[[", "{}"])


def _parsed_or_input_error(text: str) -> None:
    try:
        world = parse_world(text, "fuzz.json")
    except InputError as err:
        assert str(err).startswith("fuzz.json") and "\n" not in str(err)
    else:
        world.surfaces()


@settings(max_examples=150, deadline=None)
@given(st.lists(st.tuples(st.integers(0, len(_SMALL)), st.integers(0, 3), _PIECES),
                min_size=1, max_size=4))
@example([(60, 1, "9" * 4400)]).via("an integer too long to convert")
@example([(60, 0, "[" * 3000)]).via("nesting too deep for a recursive decoder")
def test_edited_text_gives_a_world_or_an_input_error(edits: list[tuple[int, int, str]]) -> None:
    text = _SMALL
    for at, cut, piece in edits:
        text = text[:at] + piece + text[at + cut:]
    _parsed_or_input_error(text)


@settings(max_examples=100, deadline=None)
@given(st.text(max_size=60) | st.text(alphabet='{}[],:"0123456789.eE-+ntrufals ', max_size=60))
def test_arbitrary_text_gives_a_world_or_an_input_error(text: str) -> None:
    _parsed_or_input_error(text)


def test_small_document_is_a_valid_world() -> None:
    world = parse_world(_SMALL)
    assert [len(world.walls), len(world.doors), len(world.clutter)] == [1, 1, 1]
    assert len(world.surfaces()) == 1 + 4 + 3


def test_read_world_of_a_directory_is_an_input_error(tmp_path: Path) -> None:
    from romap.sim import read_world  # noqa: PLC0415

    with pytest.raises(InputError):
        read_world(tmp_path)
