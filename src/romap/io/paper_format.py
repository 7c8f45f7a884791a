"""Reader and writer of the paper's labelled segment files (``*.map``).

One segment a line: ``L<h>_<i>:  (x1,y1) -- (x2,y2) T`` where ``L<h>`` names the hallway and
``T`` is W, D or O. Coordinates in the file are in an unstated unit of about 10 m (a door is
about 0.085 long): :data:`PAPER_UNIT_METRES` converts them to metres and is a parameter of
:func:`read_paper_map` and :func:`write_paper_map`.
"""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np

from romap.errors import InputError
from romap.hallways.frames import assign_hallway_frames
from romap.io.atomic import atomic_write_text, read_text
from romap.io.numbers import parse_decimal, parse_integer
from romap.io.records import MAX_COORDINATE, MAX_COUNT, check_readable
from romap.labels import UNLABELLED, Label
from romap.segment_map import NO_HALLWAY, NO_SIDE, SegmentMap

#: Metres per unit of the paper's files, estimated from door widths (0.085 units ~ 0.85 m).
PAPER_UNIT_METRES = 10.0

_ID = re.compile(r"L([0-9]+)_\S+", re.IGNORECASE)  # linear: no nested or overlapping repeats
_EXPECTED = "expected 'L<h>_<i>:  (x1,y1) -- (x2,y2) T'"
_PREFIX = re.compile(r"^L(\d+)_\S", re.IGNORECASE)  # a name the reader takes hallway <h> from


def parse_paper_map(text: str, path: str | Path | None = None, scale: float = PAPER_UNIT_METRES,
                    *, estimate_frames: bool = True) -> SegmentMap:
    """Parse the text of a paper segment file; coordinates are multiplied by ``scale``.

    Raises :class:`InputError` naming the line for malformed lines, non-finite coordinates,
    zero-length segments, unknown labels, duplicate ids, and for a file with no segment.
    """
    if not (math.isfinite(scale) and scale > 0):
        raise InputError(path, f"scale must be a positive number, got {scale!r}")
    ids: list[str] = []
    seen: dict[str, int] = {}
    coords: list[tuple[float, float, float, float]] = []
    halls: list[int] = []
    labels: list[int] = []
    for number, raw in enumerate(text.splitlines(), start=1):
        line = raw.strip()
        if not line or line.startswith("#"):
            continue
        fields = _split_line(line)
        if fields is None:
            raise InputError(path, f"malformed segment line {_shorten(line)!r}, {_EXPECTED}",
                             number)
        seg_id, hall_text, numbers, code = fields
        if not seg_id.isprintable():
            raise InputError(path, f"segment id {_shorten(seg_id)!r} has a control character",
                             number)
        if seg_id in seen:
            raise InputError(path, f"duplicate segment id {seg_id!r} (first on line "
                             f"{seen[seg_id]})", number)
        seen[seg_id] = number
        xy = tuple(parse_decimal(t) for t in numbers)
        if any(v is None for v in xy):
            raise InputError(path, f"segment {seg_id!r} has a coordinate that is not a decimal "
                             "number", number)
        if not all(math.isfinite(v) for v in xy):
            raise InputError(path, f"segment {seg_id!r} has a non-finite coordinate", number)
        if not all(abs(v * scale) <= MAX_COORDINATE for v in xy):
            raise InputError(path, f"segment {seg_id!r} has a coordinate beyond 1e9 m", number)
        if xy[0] == xy[2] and xy[1] == xy[3]:
            raise InputError(path, f"segment {seg_id!r} has zero length", number)
        hall = parse_integer(hall_text)
        if hall is None or hall >= MAX_COUNT:
            raise InputError(path, f"segment {_shorten(seg_id)!r} has hallway number out of "
                             "range", number)
        if code is None:
            label = UNLABELLED
        else:
            try:
                label = int(Label.from_code(code))
            except ValueError:
                raise InputError(path, f"segment {seg_id!r} has unknown label {code!r}, "
                                 "expected W, D or O", number) from None
        ids.append(seg_id)
        coords.append(xy)  # type: ignore[arg-type]
        halls.append(hall)
        labels.append(label)
    if not ids:
        raise InputError(path, "no segments in file (empty or only comments)")
    arr = np.asarray(coords, dtype=float) * scale
    seg_map = SegmentMap(
        starts=arr[:, :2], ends=arr[:, 2:], ids=ids, hallways=np.asarray(halls),
        sides=np.full(len(ids), NO_SIDE), true_labels=np.asarray(labels),
        labels=np.full(len(ids), UNLABELLED), source=str(path) if path is not None else "",
    )
    return assign_hallway_frames(seg_map) if estimate_frames else seg_map


def read_paper_map(path: str | Path, scale: float = PAPER_UNIT_METRES) -> SegmentMap:
    """Read a paper segment file from disk (see :func:`parse_paper_map`)."""
    return parse_paper_map(read_text(path), path, scale)


def paper_name(seg_id: str, hallway: int) -> str:
    """The name of a segment in a ``.map`` file: ``L<hallway>_<id>``.

    An id that already starts with its own hallway's prefix (``L2_s0`` in hallway 2, as the
    reader names segments) is kept as it is, so ``.map`` -> any format -> ``.map`` gives back the
    same names; any other id gets the prefix (``s0`` in hallway 2 -> ``L2_s0``, ``L0_5`` in
    hallway 1 -> ``L1_L0_5``).
    """
    match = _PREFIX.match(seg_id)
    if match is not None and int(match[1]) == hallway:
        return seg_id
    return f"L{hallway}_{seg_id}"


def format_paper_map(seg_map: SegmentMap, scale: float = PAPER_UNIT_METRES,
                     *, use_predicted: bool = False, path: str | Path | None = None) -> str:
    """The paper's text format for a map; labels are the true ones unless ``use_predicted``.

    Segment names are :func:`paper_name` of id and hallway, so reading the text back gives the
    same hallways. Raises :class:`InputError` (naming ``path``) for what the format cannot hold:
    segments in no hallway, ids that are empty or contain whitespace or ``:``, two segments
    with the same name, and segments too short to survive 10 significant digits.
    """
    if not (math.isfinite(scale) and scale > 0):
        raise InputError(path, f"scale must be a positive number, got {scale!r}")
    homeless = int(np.sum(seg_map.hallways == NO_HALLWAY))
    if homeless:
        raise InputError(path, f"{homeless} segment{'s' * (homeless != 1)} "
                         f"{'have' if homeless != 1 else 'has'} no hallway; the .map format "
                         "needs one (write .json instead)")
    if len(seg_map) == 0:
        raise InputError(path, "the map has no segments and a .map file needs at least one "
                         "(write .json instead)")
    labels = seg_map.labels if use_predicted else seg_map.true_labels
    lines = []
    first: dict[str, str] = {}
    for i, seg_id in enumerate(seg_map.ids):
        if not seg_id or re.search(r"[\s:]", seg_id):
            raise InputError(path, f"segment id {seg_id!r} cannot be written to a .map file: "
                             "ids there must be non-empty, without whitespace or ':'")
        hall = int(seg_map.hallways[i])
        if hall >= MAX_COUNT:
            raise InputError(path, f"segment {seg_id!r} has hallway number out of range")
        name = paper_name(seg_id, hall)
        if name in first:
            raise InputError(path, f"segments {first[name]!r} and {seg_id!r} would both be "
                             f"named {name!r} in the .map file")
        first[name] = seg_id
        x1, y1 = seg_map.starts[i] / scale
        x2, y2 = seg_map.ends[i] / scale
        start, end = f"({x1:.10g},{y1:.10g})", f"({x2:.10g},{y2:.10g})"
        if start == end:
            raise InputError(path, f"segment {seg_id!r} is too short for the .map format "
                             "(its ends agree to 10 significant digits)")
        code = "" if labels[i] < 0 else " " + Label(int(labels[i])).code
        lines.append(f"{name}:  {start} -- {end}{code}")
    return "\n".join(lines) + "\n"


def write_paper_map(seg_map: SegmentMap, path: str | Path, scale: float = PAPER_UNIT_METRES,
                    *, use_predicted: bool = False) -> None:
    """Write a map in the paper's format, atomically (errors: see :func:`format_paper_map`)."""
    text = format_paper_map(seg_map, scale, use_predicted=use_predicted, path=path)
    check_readable(text, path, lambda t: parse_paper_map(t, path, scale, estimate_frames=False))
    atomic_write_text(path, text)


def _split_line(line: str) -> tuple[str, str, list[str], str | None] | None:
    """``(id, hallway digits, [x1, y1, x2, y2] texts, label or None)`` of a segment line, or
    None when it does not have that shape. String operations only: linear in the line."""
    head, colon, rest = line.partition(":")
    seg_id = head.strip()
    match = _ID.fullmatch(seg_id)
    if not colon or match is None or any(c.isspace() for c in seg_id):
        return None
    first, dashes, second = rest.partition("--")
    points = [_point(first), _point(second.split(")", 1)[0] + ")" if ")" in second else "")]
    if not dashes or points[0] is None or points[1] is None:
        return None
    tail = second.split(")", 1)[1].split()
    if len(tail) > 1:
        return None
    return seg_id, match[1], [*points[0], *points[1]], tail[0] if tail else None


def _point(text: str) -> list[str] | None:
    """``["x", "y"]`` of ``(x, y)`` with optional spaces, or None."""
    text = text.strip()
    if not (text.startswith("(") and text.endswith(")")):
        return None
    parts = [p.strip() for p in text[1:-1].split(",")]
    return parts if len(parts) == 2 else None


def _shorten(text: str, limit: int = 60) -> str:
    return text if len(text) <= limit else text[: limit - 3] + "..."
