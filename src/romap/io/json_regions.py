"""The regions part of a romap JSON map (version 2): writing and strict reading.

``regions`` is a list of ``{id, kind, outline, wall_lines, hallway}``: ``kind`` one of
``hallway``, ``room``, ``hall``; ``outline`` a counter-clockwise polygon ``[[x, y], ...]`` of at
least three points in metres; ``wall_lines`` ``[[[x1, y1], [x2, y2]], ...]``; ``hallway`` the
hallway id of a hallway region, else null. Each segment gives its ``region`` (id or null) and
``wall_group`` (index into its region's ``wall_lines``, or null). See ``docs/formats.md``.
"""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np

from romap.errors import InputError
from romap.io.json_lines import LocatedDict
from romap.segment_map import NO_HALLWAY, REGION_KINDS, Region, SegmentMap

REGION_KEYS = ("id", "kind", "outline", "wall_lines", "hallway")
MAX_COORDINATE = 1e9


def regions_to_document(seg_map: SegmentMap) -> list[dict[str, Any]]:
    """The ``regions`` list of a map (empty when it has none)."""
    return [
        {"id": int(r.id), "kind": r.kind,
         "outline": [[float(x), float(y)] for x, y in np.asarray(r.outline).reshape(-1, 2)],
         "wall_lines": [[[float(a[0]), float(a[1])], [float(b[0]), float(b[1])]]
                        for a, b in r.wall_lines],
         "hallway": None if r.hallway == NO_HALLWAY else int(r.hallway)}
        for _, r in sorted(seg_map.region_table.items())
    ]


def hallway_outline(seg_map: SegmentMap, hallway: int) -> list[list[float]] | None:
    """The outline of the region of hallway ``hallway``, or None when the map has none."""
    for region in seg_map.region_table.values():
        if region.kind == "hallway" and region.hallway == hallway:
            return [[float(x), float(y)] for x, y in np.asarray(region.outline).reshape(-1, 2)]
    return None


def check_points(path: str | Path | None, value: object, where: str, line: int,
            count: int | None = None) -> np.ndarray:
    ok = isinstance(value, list) and all(
        isinstance(p, list) and len(p) == 2
        and all(isinstance(v, int | float) and not isinstance(v, bool) for v in p)
        for p in value)
    if ok:
        arr = np.asarray(value, dtype=float).reshape(-1, 2)
        ok = bool(np.all(np.isfinite(arr)) and np.all(np.abs(arr) <= MAX_COORDINATE))
    if not ok or (count is not None and len(value) != count):  # type: ignore[arg-type]
        shape = f"{count} points" if count else "a list of [x, y] points"
        raise InputError(path, f"{where} must be {shape} of finite numbers (m)", line)
    return arr


def located_items(path: str | Path | None, doc: LocatedDict, name: str,
                  keys: tuple[str, ...], required: tuple[str, ...],
                  ) -> Iterator[tuple[str, LocatedDict, int]]:
    """``(where, item, line)`` of each object of the list ``doc[name]`` (none when absent),
    after the checks every such list needs: a list of objects, no key outside ``keys``, every
    key of ``required`` present; errors name the file, line and item (``regions[3]``)."""
    items = doc.get(name, [])
    if not isinstance(items, list):
        raise InputError(path, f"\"{name}\" must be a list", doc.line)
    expected = "" if required == keys else "some of "
    for k, item in enumerate(items):
        where = f"{name}[{k}]"
        line = item.line if isinstance(item, LocatedDict) else doc.line
        if not isinstance(item, LocatedDict):
            raise InputError(path, f"{where} must be an object", line)
        for key in item:
            if key not in keys:
                raise InputError(path, f"unknown key {key!r} in {where}, expected {expected}"
                                 f"{', '.join(keys)}", line)
        for key in required:
            if key not in item:
                raise InputError(path, f"missing key {key!r} in {where}", line)
        yield where, item, line


def read_regions(path: str | Path | None, doc: LocatedDict,
                 hallway_ids: set[int]) -> dict[int, Region]:
    """The validated region table of a version-2 document (``{}`` without ``regions``)."""
    table: dict[int, Region] = {}
    for where, item, line in located_items(path, doc, "regions", REGION_KEYS,
                                           ("id", "kind", "outline")):
        rid, kind, hallway = item["id"], item["kind"], item.get("hallway")
        if not (isinstance(rid, int) and not isinstance(rid, bool) and rid >= 0):
            raise InputError(path, f"{where}.id must be an integer >= 0, got {rid!r}", line)
        if rid in table:
            raise InputError(path, f"duplicate region id {rid}", line)
        if kind not in REGION_KINDS:
            raise InputError(path, f"{where}.kind must be one of {', '.join(REGION_KINDS)}, "
                             f"got {kind!r}", line)
        outline = check_points(path, item["outline"], f"{where}.outline", line)
        if len(outline) < 3:
            raise InputError(path, f"{where}.outline needs at least 3 points", line)
        lines_value = item.get("wall_lines", [])
        if not isinstance(lines_value, list):
            raise InputError(path, f"{where}.wall_lines must be a list", line)
        wall_lines = tuple(
            tuple((float(x), float(y)) for x, y in
                  check_points(path, w, f"{where}.wall_lines[{j}]", line, count=2))
            for j, w in enumerate(lines_value))
        if kind == "hallway":
            if hallway not in hallway_ids:
                raise InputError(path, f"{where} is a hallway region but its hallway "
                                 f"{hallway!r} is not in \"hallways\"", line)
        elif hallway is not None:
            raise InputError(path, f"{where} is a {kind}: its hallway must be null", line)
        table[rid] = Region(rid, kind, outline, wall_lines,  # type: ignore[arg-type]
                            NO_HALLWAY if hallway is None else int(hallway))
    return table


def check_segment_regions(path: str | Path | None, table: dict[int, Region],
                          refs: list[tuple[str, int, Any, Any]]) -> tuple[np.ndarray,
                                                                          np.ndarray]:
    """(N,) region and wall group arrays from each segment's ``(id, line, region, group)``."""
    regions = np.full(len(refs), -1, dtype=np.int64)
    groups = np.full(len(refs), -1, dtype=np.int64)
    for k, (seg_id, line, region, group) in enumerate(refs):
        for name, value in (("region", region), ("wall_group", group)):
            if value is not None and (isinstance(value, bool) or not isinstance(value, int)):
                raise InputError(path, f"segment {seg_id!r} {name} must be an integer or null, "
                                 f"got {value!r}", line)
        if region is None:
            if group is not None:
                raise InputError(path, f"segment {seg_id!r} has a wall_group but no region",
                                 line)
            continue
        if region not in table:
            raise InputError(path, f"segment {seg_id!r} has region {region}, which is not in "
                             "\"regions\"", line)
        n_lines = len(table[region].wall_lines)
        if group is not None and not 0 <= group < n_lines:
            raise InputError(path, f"segment {seg_id!r} wall_group {group} is not a wall line "
                             f"of region {region} ({n_lines} lines)", line)
        regions[k] = region
        groups[k] = -1 if group is None else group
    return regions, groups
