"""The doorways part of a romap JSON map (version 3): writing and strict reading.

``doorways`` is a list of ``{centre, width, regions}``: ``centre`` ``[x, y]`` in metres (the
middle of the opening), ``width`` in metres (> 0), ``regions`` the ids ``[a, b]`` (a < b) of the
two regions it joins, both in the map's ``regions``. Written by ``romap map`` from region
finding (:func:`romap.regions.doorways.find_doorways`). See ``docs/formats.md``.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path
from typing import Any, Protocol

from romap.errors import InputError
from romap.io.json_lines import LocatedDict
from romap.io.json_regions import MAX_COORDINATE, located_items
from romap.segment_map import Region

DOORWAY_KEYS = ("centre", "width", "regions")
#: Widest doorway accepted (m): anything wider is a broken file, not an opening.
MAX_DOORWAY_WIDTH = 1e6


class DoorwayLike(Protocol):
    """What the writer needs of a doorway (:class:`romap.regions.Doorway`)."""

    centre: tuple[float, float]
    width: float
    regions: tuple[int, int]


def doorways_to_document(doorways: Sequence[DoorwayLike]) -> list[dict[str, Any]]:
    """The ``doorways`` list of a map, sorted by region pair then centre."""
    items = [{"centre": [float(d.centre[0]), float(d.centre[1])], "width": float(d.width),
              "regions": [int(min(d.regions)), int(max(d.regions))]} for d in doorways]
    return sorted(items, key=lambda d: (d["regions"], d["centre"]))


def _is_coordinate(value: object) -> bool:
    return (isinstance(value, int | float) and not isinstance(value, bool)
            and math.isfinite(value) and abs(value) <= MAX_COORDINATE)


def _is_id(value: object) -> bool:
    return isinstance(value, int) and not isinstance(value, bool) and value >= 0


def read_doorways(path: str | Path | None, doc: LocatedDict,
                  table: dict[int, Region]) -> list[dict[str, Any]]:
    """The validated ``doorways`` of a version-3 document as plain dicts (``[]`` without)."""
    out = []
    for where, item, line in located_items(path, doc, "doorways", DOORWAY_KEYS, DOORWAY_KEYS):
        centre = item["centre"]
        if not (isinstance(centre, list) and len(centre) == 2 and all(map(_is_coordinate, centre))):
            raise InputError(path, f"{where}.centre must be [x, y], two finite numbers (m), got "
                             f"{centre!r}", line)
        width = item["width"]
        if not (isinstance(width, int | float) and not isinstance(width, bool)
                and 0.0 < width <= MAX_DOORWAY_WIDTH):  # NaN fails both comparisons
            raise InputError(path, f"{where}.width must be a number > 0 (m), got {width!r}",
                             line)
        pair = item["regions"]
        if not (isinstance(pair, list) and len(pair) == 2 and all(map(_is_id, pair))
                and pair[0] < pair[1]):
            raise InputError(path, f"{where}.regions must be two region ids [a, b] with "
                             f"a < b, got {pair!r}", line)
        missing = [r for r in pair if r not in table]
        if missing:
            raise InputError(path, f"{where} joins region {missing[0]}, which is not in "
                             "\"regions\"", line)
        out.append({"centre": (float(centre[0]), float(centre[1])), "width": float(width),
                    "regions": (int(pair[0]), int(pair[1]))})
    return out
