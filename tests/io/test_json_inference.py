"""map.json's per-segment ``inference`` key: round trip, absent unless given, bad values refused."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from romap.errors import InputError
from romap.io.json_format import format_json_map, parse_json_map, read_json_map, write_json_map
from romap.segment_map import INFERENCE_METHODS, NO_INFERENCE, SegmentMap


def small_map() -> SegmentMap:
    seg_map = SegmentMap.from_arrays([[0, 1], [1.2, 1], [0, -1], [1, -1]],
                                     [[1, 1], [2, 1], [0.9, -1], [3, -1]],
                                     hallways=[0, 0, 0, -1], sides=[1, 1, -1, -1])
    seg_map.labels[:] = [0, 1, 2, 0]
    return seg_map


def test_round_trip(tmp_path: Path) -> None:
    seg_map = small_map()
    seg_map.inference = np.array([0, 1, 2, NO_INFERENCE], dtype=np.int8)
    write_json_map(seg_map, tmp_path / "m.json")
    doc = json.loads((tmp_path / "m.json").read_text())
    assert [s["inference"] for s in doc["segments"]] == [*INFERENCE_METHODS, None]
    assert doc["version"] == 3
    back = read_json_map(tmp_path / "m.json")
    np.testing.assert_array_equal(back.inference, seg_map.inference)
    np.testing.assert_array_equal(back.subset([1, 2]).inference, [1, 2])


def test_absent_unless_the_labeller_says() -> None:
    text = format_json_map(small_map())
    assert "inference" not in text
    assert parse_json_map(text, "m.json").inference is None


@pytest.mark.parametrize("value", ["guessed", 1, ["exact"]])
def test_bad_values_are_refused(value) -> None:
    doc = json.loads(format_json_map(small_map()))
    doc["segments"][2]["inference"] = value
    with pytest.raises(InputError, match=r"segment '.*' inference must be one of exact, "
                                         r"sampled, unconverged or null") as info:
        parse_json_map(json.dumps(doc, indent=1), "m.json")
    assert "m.json" in str(info.value)
