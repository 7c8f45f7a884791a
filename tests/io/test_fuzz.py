"""Property-based fuzz: every reader, fed any text or bytes, raises nothing but InputError."""

from __future__ import annotations

from collections.abc import Callable

from hypothesis import given
from hypothesis import strategies as st

from romap.errors import InputError
from romap.io import read_map
from romap.io.csv_format import format_csv_map, parse_csv_map
from romap.io.json_format import format_json_map, parse_json_map
from romap.io.paper_format import format_paper_map, parse_paper_map
from romap.segment_map import SegmentMap
from tests.fuzzing import fuzz, scratch_file
from tests.io.random_maps import random_map

PARSERS: dict[str, Callable[[str, str], SegmentMap]] = {
    ".map": parse_paper_map,
    ".json": parse_json_map,
    ".csv": parse_csv_map,
}
VALID = {
    ".map": format_paper_map(random_map(0, n=4, all_in_hallways=True)),
    ".json": format_json_map(random_map(1, n=4)),
    ".csv": format_csv_map(random_map(2, n=4)),
}
# Characters that matter to the three syntaxes, so random text often gets past the first check.
SYNTAX = st.sampled_from(list('{}[]",:.-+eE0123456789 \n\t()LWDOnull_truefalseNaInfity#\x00'))
FUZZ = fuzz(0.6)


def _only_input_errors(parse: Callable[[str, str], SegmentMap], text: str) -> None:
    try:
        parse(text, "f")
    except InputError as err:
        assert "\n" not in str(err)


@FUZZ
@given(kind=st.sampled_from(sorted(PARSERS)), text=st.text(max_size=300))
def test_arbitrary_text(kind: str, text: str) -> None:
    _only_input_errors(PARSERS[kind], text)


@FUZZ
@given(kind=st.sampled_from(sorted(PARSERS)),
       text=st.lists(SYNTAX, max_size=200).map("".join))
def test_syntax_soup(kind: str, text: str) -> None:
    _only_input_errors(PARSERS[kind], text)


@FUZZ
@given(kind=st.sampled_from(sorted(PARSERS)), data=st.data())
def test_mutated_valid_files(kind: str, data: st.DataObject) -> None:
    text = VALID[kind]
    for _ in range(data.draw(st.integers(1, 4))):
        pos = data.draw(st.integers(0, len(text)))
        cut = data.draw(st.integers(0, 5))
        insert = data.draw(st.text(SYNTAX, max_size=4) | st.text(max_size=3))
        text = text[:pos] + insert + text[pos + cut:]
    _only_input_errors(PARSERS[kind], text)


@FUZZ
@given(kind=st.sampled_from(sorted(PARSERS)), blob=st.binary(max_size=300),
       valid_prefix=st.booleans())
def test_arbitrary_bytes_on_disk(kind: str, blob: bytes, valid_prefix: bool) -> None:
    data = (VALID[kind].encode() if valid_prefix else b"") + blob
    path = scratch_file(f"m{kind}")
    path.write_bytes(data)
    try:
        read_map(path)
    except InputError as err:
        assert "\n" not in str(err)
