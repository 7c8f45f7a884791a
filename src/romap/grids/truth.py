"""Room truth drawn by hand for a grid: polygons in metres, read strictly, rasterised for scoring.

A truth file (format ``romap-room-truth``, version 1) holds one polygon per true region (room,
hall or hallway) along the free side of its walls, in the map frame::

    {"format": "romap-room-truth", "version": 1, "log": "...", "how": "...",
     "regions": [{"name": "room T1", "kind": "room", "polygon": [[x, y], ...]}, ...]}

Wall bands and door openings are left between the polygons, as in the simulated floor plans'
truth. The true doorways follow from the drawing and the grid (:func:`truth_doorways`): the regions
grow over the free cells beside them (at most ``DRAWN_MARGIN``, never through a wall) and every
stretch where two of them meet is a doorway. Parts of a map the drawer could not read are left
out; scoring is restricted to the grown regions' cells (:func:`grown_truth`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from matplotlib.path import Path as PolygonPath

from romap.errors import InputError
from romap.grids.occupancy import OccupancyGrid

FORMAT = "romap-room-truth"
KINDS = ("hallway", "room", "hall")
#: A doorway of the truth is a stretch where two grown regions meet at least this wide (m).
MIN_DOOR_WIDTH = 0.5
#: Drawn regions grow this far (m) over free cells beside them (wall bands, door openings).
DRAWN_MARGIN = 0.5


@dataclass(frozen=True)
class TruthRoom:
    """A region drawn by hand: its name, kind and (K, 2) polygon in metres."""

    name: str
    kind: str
    polygon: np.ndarray


def _region(path: Path, k: int, item: object) -> TruthRoom:
    where = f"regions[{k}]"
    if not isinstance(item, dict) or not {"name", "kind", "polygon"} <= item.keys():
        raise InputError(path, f"{where}: expected an object with name, kind and polygon")
    if item["kind"] not in KINDS:
        raise InputError(path, f"{where}.kind: expected one of {', '.join(KINDS)}, "
                         f"got {item['kind']!r}")
    poly = item["polygon"]
    ok = (isinstance(poly, list) and len(poly) >= 3
          and all(isinstance(p, list) and len(p) == 2
                  and all(isinstance(v, int | float) and not isinstance(v, bool)
                          and math.isfinite(v) for v in p) for p in poly))
    if not ok:
        raise InputError(path, f"{where}.polygon: expected at least 3 [x, y] points of finite "
                         "numbers (metres)")
    return TruthRoom(str(item["name"]), item["kind"], np.asarray(poly, dtype=float))


def read_room_truth(path: str | Path) -> list[TruthRoom]:
    """The regions of a truth file (see the module docstring); bad files raise
    :class:`InputError` naming the file and key."""
    from romap.io.atomic import read_text  # noqa: PLC0415
    from romap.io.json_lines import DuplicateKeyError, JsonSyntaxError, loads_located  # noqa: PLC0415

    path = Path(path)
    try:  # the strict decoder of map and model files: no 5,000-digit integers, no deep nesting
        doc = loads_located(read_text(path))
    except JsonSyntaxError as err:
        raise InputError(path, f"not JSON: {err.reason}", err.line) from None
    except DuplicateKeyError as err:
        raise InputError(path, f"not JSON: duplicate key {err.key!r} in object", err.line) from None
    if not isinstance(doc, dict) or doc.get("format") != FORMAT or doc.get("version") != 1:
        raise InputError(path, f"format: expected {FORMAT!r} version 1")
    regions = doc.get("regions")
    if not isinstance(regions, list) or not regions:
        raise InputError(path, "regions: expected a non-empty list")
    return [_region(path, k, item) for k, item in enumerate(regions)]


def truth_cells(rooms: list[TruthRoom], grid: OccupancyGrid) -> np.ndarray:
    """(H, W) index of the truth region holding each free cell's centre, -1 elsewhere."""
    h, w = grid.shape
    centres = grid.centre_of(np.argwhere(np.ones((h, w), dtype=bool))).reshape(h * w, 2)
    out = np.full(h * w, -1, dtype=np.int64)
    free = grid.free.ravel()
    for k, room in enumerate(rooms):
        inside = PolygonPath(room.polygon).contains_points(centres)
        out[inside & free & (out < 0)] = k
    return out.reshape(h, w)


def grown_truth(labels: np.ndarray, grid: OccupancyGrid) -> np.ndarray:
    """The drawn regions grown over the free cells around them, up to ``DRAWN_MARGIN`` steps
    of one cell (4-neighbour, never through a wall): wall bands and door openings split
    between the regions beside them. Cells it leaves at -1 are undrawn space."""
    from romap.regions.partition import grow  # noqa: PLC0415

    steps = math.ceil(DRAWN_MARGIN / grid.resolution)
    return grow(labels, grid.free, steps)


def truth_doorways(labels: np.ndarray, grid: OccupancyGrid) -> list[tuple[float, float]]:
    """Centres (m) of the openings between drawn regions: where the grown regions
    (:func:`grown_truth`) meet, one per stretch at least ``MIN_DOOR_WIDTH`` wide, found the way
    the region finder's doorways are (:func:`romap.regions.doorways.find_doorways`)."""
    from romap.regions.doorways import find_doorways  # noqa: PLC0415

    found = find_doorways(grid, grown_truth(labels, grid), min_width=MIN_DOOR_WIDTH)
    return [d.centre for d in found]
