"""The romap JSON map: exact round trips and an exact message for every kind of bad input."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from romap.errors import InputError
from romap.io.json_format import (
    format_json_map,
    parse_json_map,
    read_json_map,
    write_json_map,
)
from romap.io.paper_format import read_paper_map
from romap.segment_map import LEFT, NO_SIDE, RIGHT
from tests.io.random_maps import assert_same_map, random_map

ENVS = ("a", "l", "n", "u")


@pytest.mark.parametrize("env", ENVS)
def test_shared_maps_round_trip_exactly(segments_dir: Path, tmp_path: Path, env: str) -> None:
    seg_map = read_paper_map(segments_dir / f"{env}.map")
    write_json_map(seg_map, tmp_path / "m.json")
    again = read_json_map(tmp_path / "m.json")
    assert_same_map(seg_map, again)
    assert again.source == seg_map.source
    assert [p.name for p in tmp_path.iterdir()] == ["m.json"]  # no temporary file left


@pytest.mark.parametrize("seed", range(6))
def test_random_maps_round_trip_exactly(tmp_path: Path, seed: int) -> None:
    seg_map = random_map(seed, optional=seed % 2 == 0)
    write_json_map(seg_map, tmp_path / "r.json")
    assert_same_map(seg_map, read_json_map(tmp_path / "r.json"))


def test_missing_frames_are_estimated_and_nulls_default() -> None:
    text = json.dumps({"format": "romap-map", "version": 1, "segments": [
        {"id": "a", "start": [0, 0], "end": [4, 0], "hallway": 0},
        {"id": "b", "start": [0, 2], "end": [4, 2], "hallway": 0},
        {"id": "c", "start": [9, 9], "end": [9, 10]}]})
    seg_map = parse_json_map(text, "m.json")
    assert seg_map.frames[0].width == pytest.approx(2.0)
    assert list(seg_map.hallways) == [0, 0, -1]
    # null sides of hallway segments come from the frame (centre line y = 1); none stays none
    assert list(seg_map.sides) == [RIGHT, LEFT, NO_SIDE]
    assert seg_map.marginals is None and seg_map.support is None
    assert not seg_map.has_truth


def test_writer_puts_one_segment_per_line_and_reader_names_it() -> None:
    seg_map = random_map(3, n=5)
    lines = format_json_map(seg_map).splitlines()
    index = next(i for i, s in enumerate(lines) if seg_map.ids[3] in s)
    lines[index] = lines[index].replace('"true_label": ', '"true_label": "X", "x": ')
    with pytest.raises(InputError) as info:
        parse_json_map("\n".join(lines), "m.json")
    assert str(info.value).startswith(f"m.json:{index + 1}: ")


def _doc(segments: object = None, **top: object) -> str:
    doc: dict[str, object] = {"format": "romap-map", "version": 1}
    doc.update(top)
    if segments is None:
        segments = [{"id": "s0", "start": [0, 0], "end": [1, 0], "label": "W"}]
    doc["segments"] = segments
    return json.dumps(doc)


def _seg(**fields: object) -> dict[str, object]:
    seg: dict[str, object] = {"id": "s1", "start": [0.0, 1.0], "end": [2.0, 1.0]}
    seg.update(fields)
    return seg


FRAME = {"id": 0, "origin": [0, 0], "axis": [1, 0], "width": 2}

BAD = [
    ("", "m.json:1: not valid JSON: Expecting value (column 1)"),
    ('{"format": "romap-map",\n "version": 1,\n "segments": [}',
     "m.json:3: not valid JSON: Expecting value (column 15)"),
    ("[1, 2]", 'm.json:1: expected a JSON object with "format": "romap-map", got a list'),
    ('{"version": 1, "segments": []}', "m.json:1: missing key 'format' in the map object"),
    ('{"format": "romap-map", "segments": []}',
     "m.json:1: missing key 'version' in the map object"),
    ('{"format": "romap-map", "version": 1}',
     "m.json:1: missing key 'segments' in the map object"),
    (_doc(version=4),
     "m.json:1: unsupported romap map version 4, this romap reads versions 1, 2, 3"),
    (_doc(version="1"),
     'm.json:1: unsupported romap map version "1", this romap reads versions 1, 2, 3'),
    (_doc(format="geojson"),
     'm.json:1: not a romap map: "format" is "geojson", expected "romap-map"'),
    (_doc(colour="red"), "m.json:1: unknown key 'colour' in the map object, expected some of "
     "format, version, frame, units, source, misalignment_score, hallways, segments"),
    ('{"format": "romap-map", "version": 1, "version": 1, "segments": []}',
     "m.json:1: duplicate key 'version' in object"),
    (_doc(units="ft"), "m.json:1: unsupported units 'ft', expected 'm' (metres)"),
    (_doc(frame=3), 'm.json:1: "frame" must be a string, got a number'),
    (_doc({}), 'm.json:1: "segments" must be a list, got an object'),
    (_doc([3]), "m.json:1: segments[0] must be an object, got a number"),
    (_doc([{"id": "s", "end": [1, 1]}]), "m.json:1: missing key 'start' in segments[0]"),
    (_doc([_seg(lable="W")]), "m.json:1: unknown key 'lable' in segments[0], expected some of "
     "id, start, end, hallway, side, label, true_label, marginals, support, scan_support"),
    (_doc([_seg(id=7)]), "m.json:1: segments[0].id must be a string, got 7"),
    (_doc([_seg(id="")]),
     "m.json:1: segment id '' is not a non-empty printable name without outer spaces"),
    (_doc([_seg(start=[0, float("nan")])]), "m.json:1: segment 's1' has a non-finite coordinate"),
    (_doc([_seg(end=[float("inf"), 0])]), "m.json:1: segment 's1' has a non-finite coordinate"),
    (_doc([_seg(end=[1e400, 0])]), "m.json:1: segment 's1' has a non-finite coordinate"),
    (_doc([_seg(end=[1e300, 0])]), "m.json:1: segment 's1' has a coordinate beyond 1e9 m"),
    (_doc([_seg(hallway=2**70)]), "m.json:1: segment 's1' has hallway 1180591620717411303424, "
     "expected an integer >= 0 or none"),
    (_doc(hallways=[{**FRAME, "width": 1e10}]),
     "m.json:1: hallway 0 has an origin or width beyond 1e9 m"),
    (_doc([_seg(end=[0.0, 1.0])]), "m.json:1: segment 's1' has zero length"),
    (_doc([_seg(start=[0, 1, 2])]),
     "m.json:1: segment 's1' start must be [x, y] (two numbers), got [0, 1, 2]"),
    (_doc([_seg(end=["1", 0])]),
     "m.json:1: segment 's1' end must be [x, y] (two numbers), got [\"1\", 0]"),
    (_doc([_seg(label="X")]),
     "m.json:1: segment 's1' has unknown label 'X', expected W, D, O or none"),
    (_doc([_seg(true_label="wall")]),
     "m.json:1: segment 's1' has unknown label 'wall', expected W, D, O or none"),
    (_doc([_seg(label=1)]), "m.json:1: segment 's1' label must be a string or null, got 1"),
    (_doc([_seg(side="up")]),
     "m.json:1: segment 's1' has unknown side 'up', expected left, right or none"),
    (_doc([_seg(hallway=-1)]),
     "m.json:1: segment 's1' has hallway -1, expected an integer >= 0 or none"),
    (_doc([_seg(hallway=1.5)]),
     "m.json:1: segment 's1' hallway must be an integer or null, got 1.5"),
    (_doc([_seg(support=-3)]),
     "m.json:1: segment 's1' has support -3, expected an integer >= 0"),
    (_doc([_seg(), _seg()]), "m.json:1: duplicate segment id 's1' (first on line 1)"),
    (_doc([_seg(marginals=[0.5, 0.5])]),
     "m.json:1: segment 's1' has 2 marginals, expected 3 (W, D, O)"),
    (_doc([_seg(marginals=[0.5, 0.6, 0.1])]),
     "m.json:1: segment 's1' has marginals summing to 1.2, expected 1"),
    (_doc([_seg(marginals=[1.5, -0.5, 0.0])]),
     "m.json:1: segment 's1' has a marginal outside [0, 1]"),
    (_doc([_seg(marginals="W")]), "m.json:1: segment 's1' marginals must be a list [pW, pD, pO] "
     'of numbers or null, got "W"'),
    (_doc([_seg(marginals=[1, 0, 0]), _seg(id="s2", label="W")]),
     "m.json:1: segment 's2' lacks marginals but segment 's1' has them; give them for every "
     "segment or for none"),
    (_doc([_seg(label="W"), _seg(id="s2"), _seg(id="s3", label="D", marginals=[0, 1, 0])]),
     "m.json:1: segment 's3' has marginals but segment 's1' lacks them; give them for every "
     "segment or for none"),
    (_doc(hallways={}), 'm.json:1: "hallways" must be a list, got an object'),
    (_doc(hallways=[{**FRAME, "axis": [1, 1]}]),
     "m.json:1: hallway 0 axis (1.0, 1.0) is not a unit vector"),
    (_doc(hallways=[{**FRAME, "width": 0}]), "m.json:1: hallway 0 has width 0.0, expected > 0"),
    (_doc(hallways=[{**FRAME, "origin": [float("nan"), 0]}]),
     "m.json:1: hallway 0 has a non-finite origin, axis or width"),
    (_doc(hallways=[FRAME, FRAME]), "m.json:1: duplicate hallway id 0"),
    (_doc(hallways=[{"id": 0}]), "m.json:1: missing key 'origin' in hallways[0]"),
    ("[" * 50000, "m.json: not valid JSON: nested too deeply"),
]


@pytest.mark.parametrize(("text", "message"), BAD)
def test_bad_input_messages(text: str, message: str) -> None:
    with pytest.raises(InputError) as info:
        parse_json_map(text, "m.json")
    assert str(info.value) == message


def test_segment_errors_name_their_own_line() -> None:
    text = _doc([_seg(id="a"), _seg(id="b"), _seg(id="a")]).replace("}, {", "},\n{")
    with pytest.raises(InputError) as info:
        parse_json_map(text, "m.json")
    assert str(info.value) == "m.json:3: duplicate segment id 'a' (first on line 1)"


def test_failed_write_leaves_old_file(tmp_path: Path) -> None:
    seg_map = random_map(1, n=4)
    target = tmp_path / "m.json"
    write_json_map(seg_map, target)
    before = target.read_bytes()
    seg_map.starts[0, 0] = np.nan
    with pytest.raises(InputError) as info:
        write_json_map(seg_map, target)
    assert str(info.value) == (f"{target}: cannot write a map with non-finite numbers as JSON "
                               "(Out of range float values are not JSON compliant)")
    assert target.read_bytes() == before
    assert [p.name for p in tmp_path.iterdir()] == ["m.json"]


def test_unlabelled_segments_may_have_null_marginals() -> None:
    text = _doc([_seg(id="s0"), _seg(label="W", marginals=[0.5, 0.25, 0.25]), _seg(id="s2")])
    seg_map = parse_json_map(text, "m.json")
    assert np.isnan(seg_map.marginals[[0, 2]]).all()
    assert seg_map.marginals[1].tolist() == [0.5, 0.25, 0.25]
    again = json.loads(format_json_map(seg_map))
    assert [s["marginals"] for s in again["segments"]] == [None, [0.5, 0.25, 0.25], None]
def test_misalignment_score_is_written_and_checked(tmp_path) -> None:
    from romap.io.json_format import read_json_map, write_json_map  # noqa: PLC0415
    from romap.segment_map import SegmentMap  # noqa: PLC0415

    seg_map = SegmentMap.from_arrays([[0.0, 0.0]], [[1.0, 0.0]])
    path = tmp_path / "m.json"
    write_json_map(seg_map, path, misalignment_score=0.75)
    assert '"misalignment_score": 0.75' in path.read_text()
    assert len(read_json_map(path)) == 1
    write_json_map(seg_map, path, misalignment_score=float("nan"))
    assert '"misalignment_score": null' in path.read_text()
    write_json_map(seg_map, path)
    assert "misalignment_score" not in path.read_text()
    path.write_text(path.read_text().replace('"source": ""', '"source": "", '
                                             '"misalignment_score": 1.5'))
    with pytest.raises(InputError, match="misalignment_score"):
        read_json_map(path)
