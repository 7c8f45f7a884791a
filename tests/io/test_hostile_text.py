"""Findings of the hostile-input review (issue 15) on the text map readers, one test each, with
the class around each example: huge integers, backtracking, control characters, surrogates,
Python-only number syntax."""

from __future__ import annotations

import pytest

from romap.errors import InputError
from romap.io.csv_format import parse_csv_map
from romap.io.json_format import format_json_map, parse_json_map
from romap.io.numbers import parse_decimal, parse_integer
from romap.io.paper_format import parse_paper_map
from romap.limits import MAX_NUMBER_CHARS
from tests.io.random_maps import random_map

CSV_HEADER = "id,x1,y1,x2,y2,hallway\n"


@pytest.mark.parametrize(("text", "reason"), [
    ("L" + "1" * 5000 + "_0:  (0,0) -- (1,1) W", "has hallway number out of range"),
    ("L1_0:  (" + "1" * 50_000, "malformed segment line"),
    ("L1_0:  (" + "1" * 50_000 + ",0) -- (1,1) W", "not a decimal number"),
    ("L1_0:  (" + "(" * 50_000 + ",0) -- (1,1) W", "not a decimal number"),
    ("L1_0:  (0,0) -- (1," + "-" * 50_000 + ") W", "not a decimal number"),
    ("L" + "1" * 50_000, "malformed segment line"),
    ("L1_\x00:  (0,0) -- (1,1) W", "control character"),
    ("L1_a\x1b[2J:  (0,0) -- (1,1) W", "control character"),
    ("L1_0:  (1_0,0) -- (1,1) W", "not a decimal number"),
    ("L1_0:  (0x10,0) -- (1,1) W", "not a decimal number"),
    ("L1_0:  (0,0) -- (1,1) W extra", "malformed segment line"),
])
def test_paper_reader_refuses_in_one_line(text: str, reason: str) -> None:
    with pytest.raises(InputError) as info:
        parse_paper_map(text + "\n", "hostile.map")
    message = str(info.value)
    assert message.startswith("hostile.map:1: ") and reason in message
    assert "\n" not in message and len(message) < 300


def test_paper_reader_keeps_accepting_the_papers_syntax() -> None:
    text = "L0_1:  ( 1.5 , -2 ) -- (.5,3e-1) W\nl2_x:(0,0)--(1.,1) d\nL3_7:  (0,0) -- (1,1)\n"
    seg_map = parse_paper_map(text, "ok.map", scale=1.0)
    assert seg_map.ids == ["L0_1", "l2_x", "L3_7"]
    assert list(seg_map.hallways) == [0, 2, 3]
    assert seg_map.starts[0].tolist() == [1.5, -2.0] and seg_map.ends[0].tolist() == [0.5, 0.3]
    assert list(seg_map.true_labels) == [0, 1, -1]


@pytest.mark.parametrize(("cell", "reason"), [
    ("1_0", "'1_0' is not a decimal number"),
    ("0x1", "not a decimal number"),
    ("1" * 5000, "is not a decimal number"),
])
def test_csv_reader_refuses_python_only_numbers(cell: str, reason: str) -> None:
    with pytest.raises(InputError) as info:
        parse_csv_map(f"{CSV_HEADER}a,{cell},0,2,2,\n", "hostile.csv")
    assert str(info.value).startswith("hostile.csv:2: ") and reason in str(info.value)


def test_csv_reader_refuses_a_hallway_of_thousands_of_digits() -> None:
    with pytest.raises(InputError, match=r"column hallway: .* is not an integer"):
        parse_csv_map(f"{CSV_HEADER}a,0,0,2,2,{'9' * 5000}\n", "hostile.csv")


@pytest.mark.parametrize(("token", "value"), [
    ("1", 1.0), ("-1.5e3", -1500.0), (".5", 0.5), ("1.", 1.0), ("+2E-2", 0.02)])
def test_parse_decimal_reads_decimal_notation(token: str, value: float) -> None:
    assert parse_decimal(token) == value


@pytest.mark.parametrize("token", ["1_0", " 1", "1 ", "", ".", "e5", "1e", "0x1", "١",
                                   "1" * (MAX_NUMBER_CHARS + 1)])
def test_parse_decimal_and_integer_refuse_the_rest(token: str) -> None:
    assert parse_decimal(token) is None
    assert parse_integer(token) is None


def _json_with_source(source_literal: str) -> str:
    text = format_json_map(random_map(3, n=3))
    return text.replace('"source": "random map 3"', f'"source": {source_literal}', 1)


def test_json_reader_refuses_a_lone_surrogate_in_source() -> None:
    text = _json_with_source('"\\ud800"')
    assert '"\\ud800"' in text
    with pytest.raises(InputError, match="lone surrogate"):
        parse_json_map(text, "hostile.json")


def test_json_reader_refuses_an_integer_of_thousands_of_digits() -> None:
    text = format_json_map(random_map(3, n=3)).replace('"version": 3', '"version": ' + "9" * 5000)
    with pytest.raises(InputError, match="an integer of 5000 digits"):
        parse_json_map(text, "hostile.json")
