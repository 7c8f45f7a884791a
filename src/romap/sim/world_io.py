"""The world JSON file (``"format": "romap-world", "version": 1``): writer.

The strict reader is :mod:`romap.sim.world_reader` (re-exported here as :func:`read_world` and
:func:`parse_world`). The layout is documented in ``docs/simulator.md``.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np

from romap.io.atomic import atomic_write_text
from romap.segment_map import NO_HALLWAY
from romap.sim.world import World
from romap.sim.world_reader import FORMAT_NAME, FORMAT_VERSION, SIDES, parse_world, read_world

__all__ = ["FORMAT_NAME", "FORMAT_VERSION", "format_world", "parse_world", "read_world",
           "world_to_dict", "write_world"]
_SIDE_NAMES = {v: k for k, v in SIDES.items()}


def _pt(p: np.ndarray | tuple[float, ...]) -> list[float]:
    return [float(v) for v in p]


def world_to_dict(world: World) -> dict[str, Any]:
    """The JSON-ready dictionary of a world (floats kept exact)."""
    return {
        "format": FORMAT_NAME,
        "version": FORMAT_VERSION,
        "name": world.name,
        "style": world.style,
        "seed": world.seed,
        "units": "m",
        "frame": "map",
        "parameters": {k: float(v) for k, v in world.parameters.items()},
        "hallways": [{"id": h.id, "origin": _pt(h.frame.origin), "axis": _pt(h.frame.axis),
                      "width": h.frame.width, "length": h.length} for h in world.hallways],
        "walls": [{"id": w.id, "points": [_pt(p) for p in w.points], "label": w.label.code,
                   "hallway": _hallway(w.hallway), "side": _SIDE_NAMES[int(w.side)]}
                  for w in world.walls],
        "doors": [{"id": d.id, "start": _pt(d.start), "end": _pt(d.end),
                   "outward": _pt(d.outward), "depth": d.depth, "leaves": d.leaves,
                   "open_deg": [float(a) for a in d.open_deg], "hinge": d.hinge,
                   "hallway": _hallway(d.hallway), "side": _SIDE_NAMES[int(d.side)]}
                  for d in world.doors],
        "clutter": [{"id": c.id, "kind": c.kind, "polygon": [_pt(p) for p in c.polygon],
                     "label": c.label.code} for c in world.clutter],
        "trajectory": [_pt(row) for row in world.trajectory],
    }


def format_world(world: World) -> str:
    """The world as JSON text; one trajectory row or point a line would be long, so indent 1."""
    return json.dumps(world_to_dict(world), indent=1) + "\n"


def write_world(world: World, path: str | Path) -> None:
    """Write the world JSON atomically."""
    atomic_write_text(path, format_world(world))


def _hallway(index: int) -> int | None:
    """A hallway index as written: null for an object in no hallway (what the reader takes)."""
    return None if int(index) == NO_HALLWAY else int(index)
