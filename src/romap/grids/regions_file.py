"""``regions.json``: the regions and doorways of a grid map, beside its ``map.json``.

Layout (format ``romap-grid-regions``, version 1)::

    {"format": "romap-grid-regions", "version": 1, "source": "map.yaml",
     "grid": {"resolution": 0.05, "origin": [x, y], "shape": [rows, cols]},
     "regions": [{"id": 0, "kind": "hallway", "hallway": 0, "area": 41.2,
                  "outline": [[x, y], ...]}, ...],
     "doorways": [{"centre": [x, y], "width": 0.9, "regions": [0, 3]}, ...],
     "notes": ["..."]}

Coordinates in metres in the map frame; ``area`` is the region's free area (m²).
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from romap.io.atomic import atomic_write_text

if TYPE_CHECKING:
    from romap.grids.mapping import GridMap

FORMAT, VERSION = "romap-grid-regions", 1


def regions_document(found: GridMap) -> dict[str, object]:
    """The JSON document of ``found``'s regions and doorways."""
    grid = found.grid
    ids, counts = np.unique(found.cells[found.cells >= 0], return_counts=True)
    area = dict(zip(ids.tolist(), (counts * grid.resolution ** 2).tolist(), strict=True))
    regions = [{"id": int(r.id), "kind": r.kind, "hallway": int(r.hallway),
                "area": round(float(area.get(int(r.id), 0.0)), 4),
                "outline": np.round(np.asarray(r.outline, float), 4).tolist()}
               for _, r in sorted(found.seg_map.region_table.items())]
    doorways = [{"centre": [round(float(d.centre[0]), 4), round(float(d.centre[1]), 4)],
                 "width": round(float(d.width), 4), "regions": [int(d.regions[0]),
                                                                int(d.regions[1])]}
                for d in found.doorways]
    return {"format": FORMAT, "version": VERSION, "source": found.seg_map.source,
            "grid": {"resolution": grid.resolution, "origin": list(grid.origin),
                     "shape": list(grid.shape)},
            "regions": regions, "doorways": doorways, "notes": list(found.notes)}


def write_regions(found: GridMap, path: str | Path) -> None:
    """Write ``regions.json`` atomically."""
    atomic_write_text(path, json.dumps(regions_document(found), indent=1) + "\n")
