"""The romap JSON map document (``"format": "romap-map"``, version 3): writer and strict reader.

Version 2 added regions (:mod:`romap.io.json_regions`): a ``regions`` list, an ``outline`` per
hallway and a ``region`` and ``wall_group`` per segment. Version 3 adds ``doorways``
(:mod:`romap.io.json_doorways`), read back by :func:`read_json_doorways`. Versions 1 and 2 are
still read.

The writer puts one hallway and one segment on each line, floats in ``repr`` form so that reading
gives back exactly the same numbers. The reader checks everything and raises a one-line
:class:`~romap.errors.InputError` naming the file and the line of the bad value. See
``docs/formats.md`` for the schema.
"""

from __future__ import annotations

import json
import math
from collections.abc import Sequence
from dataclasses import replace
from pathlib import Path
from typing import Any

from romap.errors import InputError
from romap.hallways.frames import assign_hallway_frames
from romap.io.atomic import atomic_write_text, read_text
from romap.io.json_doorways import DoorwayLike, doorways_to_document, read_doorways
from romap.io.json_inference import inference_of, read_inference
from romap.io.json_lines import DuplicateKeyError, JsonSyntaxError, LocatedDict, loads_located
from romap.io.json_regions import (
    check_points,
    check_segment_regions,
    hallway_outline,
    read_regions,
    regions_to_document,
)
from romap.io.records import (
    MapBuilder,
    check_frame,
    check_readable,
    label_code,
    marginals_of,
    side_name,
)
from romap.segment_map import NO_HALLWAY, HallwayFrame, SegmentMap

FORMAT_NAME = "romap-map"
FORMAT_VERSION = 3
#: Versions this reader accepts.
READ_VERSIONS = (1, 2, 3)
_TOP_KEYS_V1 = ("format", "version", "frame", "units", "source", "misalignment_score",
                "hallways", "segments")
_TOP_KEYS_V2 = (*_TOP_KEYS_V1, "regions")
_TOP_KEYS = (*_TOP_KEYS_V2, "doorways")
#: Header keys written one per line before the hallway, region and segment lists.
_HEADER_KEYS = ("format", "version", "frame", "units", "source", "misalignment_score")
_TOP_REQUIRED = ("format", "version", "segments")
_HALLWAY_KEYS_V1 = ("id", "origin", "axis", "width")
_HALLWAY_KEYS = (*_HALLWAY_KEYS_V1, "outline")
_SEGMENT_KEYS_V1 = ("id", "start", "end", "hallway", "side", "label", "true_label", "marginals",
                    "support", "scan_support")
_SEGMENT_KEYS = (*_SEGMENT_KEYS_V1, "region", "wall_group", "inference")
_SEGMENT_REQUIRED = ("id", "start", "end")


# ----- writing ---------------------------------------------------------------------------------
def map_to_document(seg_map: SegmentMap, *, misalignment_score: float | None = None,
                    doorways: Sequence[DoorwayLike] = ()) -> dict[str, Any]:
    """The JSON-ready dictionary of a map (plain Python types only); ``misalignment_score``
    (:func:`romap.align.score.misalignment_score` of a map made from a log) is written when
    given, as null when NaN; ``doorways`` those region finding found."""
    hallways = [
        {"id": int(h), "origin": [float(f.origin[0]), float(f.origin[1])],
         "axis": [float(f.axis[0]), float(f.axis[1])], "width": float(f.width),
         "outline": hallway_outline(seg_map, h)}
        for h, f in sorted(seg_map.frames.items())
    ]
    segments = []
    for i, seg_id in enumerate(seg_map.ids):
        hall = int(seg_map.hallways[i])
        region = -1 if seg_map.regions is None else int(seg_map.regions[i])
        group = -1 if seg_map.wall_groups is None else int(seg_map.wall_groups[i])
        segments.append({
            "id": seg_id,
            "start": [float(seg_map.starts[i, 0]), float(seg_map.starts[i, 1])],
            "end": [float(seg_map.ends[i, 0]), float(seg_map.ends[i, 1])],
            "hallway": None if hall == NO_HALLWAY else hall,
            "side": side_name(seg_map.sides[i]),
            "label": label_code(seg_map.labels[i]),
            "true_label": label_code(seg_map.true_labels[i]),
            "marginals": marginals_of(seg_map, i),
            "support": None if seg_map.support is None else int(seg_map.support[i]),
            "scan_support": (None if seg_map.scan_support is None
                             else int(seg_map.scan_support[i])),
            "region": None if region < 0 else region,
            "wall_group": None if region < 0 or group < 0 else group,
        })
        if seg_map.inference is not None:  # only for labellers that say (json_inference)
            segments[-1]["inference"] = inference_of(seg_map, i)
    doc: dict[str, Any] = {"format": FORMAT_NAME, "version": FORMAT_VERSION,
                           "frame": seg_map.frame, "units": seg_map.units,
                           "source": seg_map.source}
    if misalignment_score is not None:
        score = float(misalignment_score)
        doc["misalignment_score"] = score if math.isfinite(score) else None
    doc.update(hallways=hallways, regions=regions_to_document(seg_map),
               doorways=doorways_to_document(doorways), segments=segments)
    return doc


def format_json_map(seg_map: SegmentMap, *, misalignment_score: float | None = None,
                    doorways: Sequence[DoorwayLike] = ()) -> str:
    """The JSON text of a map: header keys, then one hallway / region / doorway / segment per
    line."""
    doc = map_to_document(seg_map, misalignment_score=misalignment_score, doorways=doorways)

    def dump(value: object) -> str:
        return json.dumps(value, allow_nan=False)

    lines = ["{"]
    lines += [f"  {dump(k)}: {dump(doc[k])}," for k in _HEADER_KEYS if k in doc]
    for key in ("hallways", "regions", "doorways", "segments"):
        items = [f"    {dump(item)}" for item in doc[key]]
        end = "," if key != "segments" else ""
        if items:
            lines += [f"  {dump(key)}: [", ",\n".join(items), f"  ]{end}"]
        else:
            lines.append(f"  {dump(key)}: []{end}")
    lines.append("}")
    return "\n".join(lines) + "\n"


def write_json_map(seg_map: SegmentMap, path: str | Path, *,
                   misalignment_score: float | None = None,
                   doorways: Sequence[DoorwayLike] = ()) -> None:
    """Write a map (and its doorways) as a romap JSON document, atomically (temporary file,
    then rename)."""
    try:
        text = format_json_map(seg_map, misalignment_score=misalignment_score,
                               doorways=doorways)
    except ValueError as err:
        raise InputError(path, f"cannot write a map with non-finite numbers as JSON ({err})"
                         ) from None
    check_readable(text, path, parse_json_map)
    atomic_write_text(path, text)


# ----- reading ---------------------------------------------------------------------------------
def read_json_map(path: str | Path) -> SegmentMap:
    """Read and validate a romap JSON map file."""
    return parse_json_map(read_text(path), path)


def read_json_doorways(path: str | Path) -> list[dict[str, Any]]:
    """The doorways of a romap JSON map file (the whole file is validated): ``centre`` (x, y),
    ``width`` and ``regions`` (a, b) per doorway; ``[]`` for versions 1 and 2."""
    return _parse_document(read_text(path), path)[1]


def parse_json_map(text: str, path: str | Path | None = None) -> SegmentMap:
    """Parse and validate the text of a romap JSON map (see :func:`read_json_map`)."""
    return _parse_document(text, path)[0]


def _parse_document(text: str, path: str | Path | None) -> tuple[SegmentMap,
                                                                  list[dict[str, Any]]]:
    """The map and doorways of a romap JSON map's text, validated."""
    try:
        doc = loads_located(text)
    except JsonSyntaxError as err:
        raise InputError(path, err.reason, err.line) from None
    except DuplicateKeyError as err:
        raise InputError(path, f"duplicate key {err.key!r} in object", err.line) from None
    if not isinstance(doc, LocatedDict):
        raise InputError(path, f"expected a JSON object with \"format\": \"{FORMAT_NAME}\", "
                         f"got {_kind(doc)}", 1)
    for key in _TOP_REQUIRED:
        if key not in doc:
            raise InputError(path, f"missing key {key!r} in the map object", doc.line)
    if doc["format"] != FORMAT_NAME:
        raise InputError(path, f"not a romap map: \"format\" is {_show(doc['format'])}, "
                         f"expected \"{FORMAT_NAME}\"", doc.line)
    version = doc["version"]
    if not _is_int(version) or version not in READ_VERSIONS:
        raise InputError(path, f"unsupported romap map version {_show(version)}, this romap "
                         f"reads versions {', '.join(map(str, READ_VERSIONS))}", doc.line)
    v1 = version == 1
    known = {1: _TOP_KEYS_V1, 2: _TOP_KEYS_V2}.get(version, _TOP_KEYS)
    _check_keys(path, doc, "the map object", known, _TOP_REQUIRED)
    meta = {}
    for key, default in (("frame", "map"), ("units", "m"), ("source", "")):
        value = doc.get(key, default)
        if not isinstance(value, str):
            raise InputError(path, f"\"{key}\" must be a string, got {_kind(value)}", doc.line)
        if not _is_utf8(value):
            raise InputError(path, f"\"{key}\" holds a lone surrogate (not Unicode text)",
                             doc.line)
        meta[key] = value
    score = doc.get("misalignment_score")
    if score is not None and not (_is_number(score) and 0.0 <= score <= 1.0):
        raise InputError(path, "\"misalignment_score\" must be a number from 0 to 1 or null, "
                         f"got {_show(score)}", doc.line)
    if meta["units"] != "m":
        raise InputError(path, f"unsupported units {meta['units']!r}, expected 'm' (metres)",
                         doc.line)
    frames = _read_hallways(path, doc, v1)
    builder, refs = _read_segments(path, doc, v1)
    # hallways the file gives no frame for get an estimated one, null sides a computed one
    seg_map = assign_hallway_frames(builder.build(frames=frames, **meta))
    if v1:
        return seg_map, []
    inference = read_inference(path, doc["segments"])
    if inference is not None:
        seg_map = replace(seg_map, inference=inference)
    table = read_regions(path, doc, set(frames))
    regions, groups = check_segment_regions(path, table, refs)
    doorways = read_doorways(path, doc, table)
    if not table:
        return seg_map, doorways
    return replace(seg_map, regions=regions, region_table=table, wall_groups=groups), doorways


def _read_hallways(path: str | Path | None, doc: LocatedDict,
                   v1: bool) -> dict[int, HallwayFrame]:
    items = doc.get("hallways", [])
    if not isinstance(items, list):
        raise InputError(path, f"\"hallways\" must be a list, got {_kind(items)}", doc.line)
    frames: dict[int, HallwayFrame] = {}
    for k, item in enumerate(items):
        where = f"hallways[{k}]"
        line = item.line if isinstance(item, LocatedDict) else doc.line
        if not isinstance(item, LocatedDict):
            raise InputError(path, f"{where} must be an object, got {_kind(item)}", line)
        _check_keys(path, item, where, _HALLWAY_KEYS_V1 if v1 else _HALLWAY_KEYS,
                    _HALLWAY_KEYS_V1)
        hid = item["id"]
        if not _is_int(hid) or hid < 0:
            raise InputError(path, f"{where}.id must be an integer >= 0, got {_show(hid)}", line)
        if hid in frames:
            raise InputError(path, f"duplicate hallway id {hid}", line)
        origin = _pair(path, item["origin"], f"{where}.origin", line)
        axis = _pair(path, item["axis"], f"{where}.axis", line)
        width = item["width"]
        if not _is_number(width):
            raise InputError(path, f"{where}.width must be a number, got {_show(width)}", line)
        frames[hid] = check_frame(path, hid, origin, axis=axis, width=width, line=line)
        if item.get("outline") is not None:  # the hallway's region carries it too
            check_points(path, item["outline"], f"{where}.outline", line)
    return frames


def _read_segments(path: str | Path | None, doc: LocatedDict,
                   v1: bool) -> tuple[MapBuilder, list[tuple[str, int, Any, Any]]]:
    """The segments, and each one's ``(id, line, region, wall_group)`` for the regions check."""
    items = doc["segments"]
    if not isinstance(items, list):
        raise InputError(path, f"\"segments\" must be a list, got {_kind(items)}", doc.line)
    builder = MapBuilder(path)
    refs: list[tuple[str, int, Any, Any]] = []
    for k, item in enumerate(items):
        where = f"segments[{k}]"
        line = item.line if isinstance(item, LocatedDict) else doc.line
        if not isinstance(item, LocatedDict):
            raise InputError(path, f"{where} must be an object, got {_kind(item)}", line)
        _check_keys(path, item, where, _SEGMENT_KEYS_V1 if v1 else _SEGMENT_KEYS,
                    _SEGMENT_REQUIRED)
        seg_id = item["id"]
        if not isinstance(seg_id, str):
            raise InputError(path, f"{where}.id must be a string, got {_show(seg_id)}", line)
        fields: dict[str, Any] = {}
        for key in ("hallway", "support", "scan_support"):
            value = item.get(key)
            if value is not None and not _is_int(value):
                msg = f"segment {seg_id!r} {key} must be an integer or null, got {_show(value)}"
                raise InputError(path, msg, line)
            fields[key] = value
        for key in ("side", "label", "true_label"):
            value = item.get(key)
            if value is not None and not isinstance(value, str):
                msg = f"segment {seg_id!r} {key} must be a string or null, got {_show(value)}"
                raise InputError(path, msg, line)
            fields[key] = value
        marginals = item.get("marginals")
        if marginals is not None and not (isinstance(marginals, list)
                                          and all(_is_number(p) for p in marginals)):
            msg = (f"segment {seg_id!r} marginals must be a list [pW, pD, pO] of numbers or "
                   f"null, got {_show(marginals)}")
            raise InputError(path, msg, line)
        start = _pair(path, item["start"], f"segment {seg_id!r} start", line)
        end = _pair(path, item["end"], f"segment {seg_id!r} end", line)
        builder.add(line, seg_id, start, end, marginals=marginals, **fields)
        refs.append((seg_id, line, item.get("region"), item.get("wall_group")))
    return builder, refs


def _check_keys(path: str | Path | None, obj: LocatedDict, where: str, known: tuple[str, ...],
                required: tuple[str, ...]) -> None:
    for key in obj:
        if key not in known:
            msg = f"unknown key {key!r} in {where}, expected some of {', '.join(known)}"
            raise InputError(path, msg, obj.line)
    for key in required:
        if key not in obj:
            raise InputError(path, f"missing key {key!r} in {where}", obj.line)


def _pair(path: str | Path | None, value: object, where: str, line: int) -> list[float]:
    if not (isinstance(value, list) and len(value) == 2 and all(_is_number(v) for v in value)):
        raise InputError(path, f"{where} must be [x, y] (two numbers), got {_show(value)}", line)
    return value  # type: ignore[return-value]


def _is_utf8(text: str) -> bool:
    """Whether ``text`` can be written as UTF-8 (JSON's ``"\\ud800"`` decodes to a string that
    cannot)."""
    try:
        text.encode("utf-8")
    except UnicodeEncodeError:
        return False
    return True


def _is_int(value: object) -> bool:
    return isinstance(value, int) and not isinstance(value, bool)


def _is_number(value: object) -> bool:
    return isinstance(value, int | float) and not isinstance(value, bool)


def _kind(value: object) -> str:
    names = {dict: "an object", LocatedDict: "an object", list: "a list", str: "a string",
             bool: "a boolean", int: "a number", float: "a number", type(None): "null"}
    return names.get(type(value), type(value).__name__)


def _show(value: object, limit: int = 40) -> str:
    try:
        text = json.dumps(value)
    except (TypeError, ValueError):
        text = repr(value)
    return text if len(text) <= limit else text[: limit - 3] + "..."
