"""CSV export of a segment map, one row per segment, and a strict reader of the same table.

Columns (header row required, in any order; only ``id,x1,y1,x2,y2`` are required)::

    id,x1,y1,x2,y2,hallway,side,length,true_label,label,p_wall,p_door,p_other,support,scan_support

Coordinates and length in metres, floats in ``repr`` form (exact round trip); empty cells mean
"none". ``length`` is derived and, when present, must match the endpoints. CSV holds no hallway
frames: the reader estimates them from the segments, and gives hallway segments with an empty
``side`` the side of their hallway's frame
(:func:`romap.hallways.frames.assign_hallway_frames`).
"""

from __future__ import annotations

import csv
import io
import math
from collections.abc import Iterator
from pathlib import Path

from romap.errors import InputError
from romap.hallways.frames import assign_hallway_frames
from romap.io.atomic import atomic_write_text, read_text
from romap.io.numbers import parse_decimal, parse_integer
from romap.io.records import MapBuilder, check_readable, label_code, marginals_of, side_name
from romap.segment_map import NO_HALLWAY, SegmentMap

COLUMNS = ("id", "x1", "y1", "x2", "y2", "hallway", "side", "length", "true_label", "label",
           "p_wall", "p_door", "p_other", "support", "scan_support")
REQUIRED = ("id", "x1", "y1", "x2", "y2")
_MARGINAL_COLUMNS = ("p_wall", "p_door", "p_other")
#: Relative tolerance when checking the ``length`` column against the endpoints.
LENGTH_TOLERANCE = 1e-9


def _cell(value: object) -> str:
    return "" if value is None else repr(value) if isinstance(value, float) else str(value)


def format_csv_map(seg_map: SegmentMap) -> str:
    """The CSV text of a map (header + one row per segment)."""
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(COLUMNS)
    lengths = seg_map.lengths
    for i, seg_id in enumerate(seg_map.ids):
        hall = int(seg_map.hallways[i])
        probs = marginals_of(seg_map, i) or [None] * 3
        row = [
            seg_id, *(float(v) for v in seg_map.starts[i]), *(float(v) for v in seg_map.ends[i]),
            None if hall == NO_HALLWAY else hall, side_name(seg_map.sides[i]), float(lengths[i]),
            label_code(seg_map.true_labels[i]), label_code(seg_map.labels[i]), *probs,
            None if seg_map.support is None else int(seg_map.support[i]),
            None if seg_map.scan_support is None else int(seg_map.scan_support[i]),
        ]
        writer.writerow([_cell(v) for v in row])
    return out.getvalue()


def write_csv_map(seg_map: SegmentMap, path: str | Path) -> None:
    """Write the CSV table of a map, atomically."""
    text = format_csv_map(seg_map)
    check_readable(text, path, lambda t: parse_csv_map(t, path))
    atomic_write_text(path, text)


def read_csv_map(path: str | Path) -> SegmentMap:
    """Read and validate a CSV segment table written by :func:`write_csv_map` (or by hand)."""
    return parse_csv_map(read_text(path), path)


def parse_csv_map(text: str, path: str | Path | None = None) -> SegmentMap:
    """Parse and validate CSV text (see :func:`read_csv_map`)."""
    reader = csv.reader(io.StringIO(text, newline=""), strict=True)
    try:
        header = _header(reader, path)
        builder = MapBuilder(path)
        for row in reader:
            line = reader.line_num
            if not any(cell.strip() for cell in row):
                continue
            if len(row) != len(header):
                msg = f"row has {len(row)} cells, the header has {len(header)}"
                raise InputError(path, msg, line)
            _add_row(builder, dict(zip(header, row, strict=True)), line)
    except csv.Error as err:
        raise InputError(path, f"malformed CSV: {err}", reader.line_num) from None
    return assign_hallway_frames(builder.build(source=str(path) if path is not None else ""))


def _header(reader: Iterator[list[str]], path: str | Path | None) -> list[str]:
    for row in reader:
        if any(cell.strip() for cell in row):
            header = [cell.strip() for cell in row]
            break
    else:
        raise InputError(path, "no segments in file (empty)")
    line = reader.line_num  # type: ignore[attr-defined]  # a csv.reader
    for name in header:
        if name not in COLUMNS:
            msg = f"unknown column {name!r}, expected some of {', '.join(COLUMNS)}"
            raise InputError(path, msg, line)
        if header.count(name) > 1:
            raise InputError(path, f"duplicate column {name!r}", line)
    for name in REQUIRED:
        if name not in header:
            raise InputError(path, f"missing column {name!r} in the header", line)
    present = [c in header for c in _MARGINAL_COLUMNS]
    if any(present) and not all(present):
        raise InputError(path, "give all of p_wall, p_door, p_other or none of them", line)
    return header


def _add_row(builder: MapBuilder, cells: dict[str, str], line: int) -> None:
    path = builder.path
    seg_id = cells["id"]

    def number(name: str) -> float:
        text = cells[name].strip()
        value = parse_decimal(text)
        if value is None:
            msg = f"segment {seg_id!r} column {name}: {_shorten(text)!r} is not a decimal number"
            raise InputError(path, msg, line)
        return value

    def integer(name: str) -> int | None:
        text = cells.get(name, "").strip()
        if not text:
            return None
        value = parse_integer(text)
        if value is None:
            msg = f"segment {seg_id!r} column {name}: {_shorten(text)!r} is not an integer"
            raise InputError(path, msg, line)
        return value

    def text_or_none(name: str) -> str | None:
        return cells.get(name, "").strip() or None

    x1, y1, x2, y2 = (number(name) for name in ("x1", "y1", "x2", "y2"))
    probs = None
    if "p_wall" in cells:
        filled = [bool(cells[name].strip()) for name in _MARGINAL_COLUMNS]
        if any(filled) and not all(filled):
            msg = f"segment {seg_id!r} has some of p_wall, p_door, p_other empty"
            raise InputError(path, msg, line)
        if all(filled):
            probs = [number(name) for name in _MARGINAL_COLUMNS]
    builder.add(line, seg_id, (x1, y1), (x2, y2), hallway=integer("hallway"),
                side=text_or_none("side"), true_label=text_or_none("true_label"),
                label=text_or_none("label"), marginals=probs, support=integer("support"),
                scan_support=integer("scan_support"))
    if cells.get("length", "").strip():
        given, actual = number("length"), math.hypot(x2 - x1, y2 - y1)
        if not abs(given - actual) <= LENGTH_TOLERANCE * max(1.0, actual):
            msg = (f"segment {seg_id!r} has length {given!r} but its endpoints are "
                   f"{actual!r} apart")
            raise InputError(path, msg, line)


def _shorten(text: str, limit: int = 40) -> str:
    return text if len(text) <= limit else text[: limit - 3] + "..."
