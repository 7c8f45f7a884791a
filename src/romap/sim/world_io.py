"""The world JSON file (``"format": "romap-world", "version": 1``): write, read and validate.

Every problem found when reading raises :class:`~romap.errors.InputError` naming the file, the
line for JSON syntax errors, and otherwise the object (``doors[3] 'door-3'``) and what was wrong.
The layout is documented in ``docs/simulator.md``.
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

import numpy as np

from romap.errors import InputError
from romap.io.atomic import atomic_write_text, read_text
from romap.labels import Label
from romap.segment_map import LEFT, NO_HALLWAY, NO_SIDE, RIGHT, HallwayFrame
from romap.sim.world import Clutter, Door, SimHallway, Wall, World

FORMAT_NAME = "romap-world"
FORMAT_VERSION = 1
_SIDES = {"left": LEFT, "right": RIGHT, None: NO_SIDE}
_SIDE_NAMES = {v: k for k, v in _SIDES.items()}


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
                   "hallway": w.hallway, "side": _SIDE_NAMES[int(w.side)]} for w in world.walls],
        "doors": [{"id": d.id, "start": _pt(d.start), "end": _pt(d.end),
                   "outward": _pt(d.outward), "depth": d.depth, "leaves": d.leaves,
                   "open_deg": [float(a) for a in d.open_deg], "hinge": d.hinge,
                   "hallway": d.hallway, "side": _SIDE_NAMES[int(d.side)]} for d in world.doors],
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


def read_world(path: str | Path) -> World:
    """Read and validate a world JSON file."""
    return parse_world(read_text(path), path)


class _Checker:
    """Small typed accessors that raise one-line InputErrors naming where the problem is."""

    def __init__(self, path: str | Path | None) -> None:
        self.path = path

    def fail(self, where: str, reason: str) -> InputError:
        return InputError(self.path, f"{where}: {reason}" if where else reason)

    def get(self, obj: Any, key: str, where: str, default: Any = ...) -> Any:
        if not isinstance(obj, dict):
            raise self.fail(where, f"expected an object, got {type(obj).__name__}")
        if key not in obj:
            if default is ...:
                raise self.fail(where, f"missing key {key!r}")
            return default
        return obj[key]

    def number(self, value: Any, where: str, *, minimum: float | None = None) -> float:
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise self.fail(where, f"expected a number, got {value!r}")
        if not math.isfinite(value):
            raise self.fail(where, f"expected a finite number, got {value!r}")
        if minimum is not None and value < minimum:
            raise self.fail(where, f"must be at least {minimum}, got {value!r}")
        return float(value)

    def integer(self, value: Any, where: str) -> int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise self.fail(where, f"expected an integer, got {value!r}")
        return int(value)

    def points(self, value: Any, where: str, *, width: int = 2, least: int = 1) -> np.ndarray:
        if not isinstance(value, list) or len(value) < least:
            row = "[x, y]" if width == 2 else "[t, x, y, theta]"
            raise self.fail(where, f"expected a list of at least {least} {row} rows")
        rows = []
        for k, row in enumerate(value):
            if not isinstance(row, list) or len(row) != width:
                raise self.fail(f"{where}[{k}]", f"expected a list of {width} numbers, got {row!r}")
            rows.append([self.number(v, f"{where}[{k}]") for v in row])
        return np.array(rows, float).reshape(-1, width)

    def label(self, value: Any, where: str) -> Label:
        try:
            return Label.from_code(value) if isinstance(value, str) else Label(-99)
        except ValueError:
            raise self.fail(where, f"unknown label {value!r}, expected W, D or O") from None

    def side(self, value: Any, where: str) -> int:
        if not (value is None or isinstance(value, str)) or value not in _SIDES:
            raise self.fail(where, f"unknown side {value!r}, expected 'left', 'right' or null")
        return _SIDES[value]

    def string(self, value: Any, where: str) -> str:
        if not isinstance(value, str) or not value:
            raise self.fail(where, f"expected a non-empty string, got {value!r}")
        return value


def parse_world(text: str, path: str | Path | None = None) -> World:
    """Parse and validate world JSON text (see :func:`read_world`)."""
    try:
        doc = json.loads(text)
    except json.JSONDecodeError as err:
        raise InputError(path, f"invalid JSON: {err.msg}", err.lineno) from None
    c = _Checker(path)
    if not isinstance(doc, dict) or doc.get("format") != FORMAT_NAME:
        raise c.fail("", f"not a romap world file (expected \"format\": \"{FORMAT_NAME}\")")
    version = doc.get("version")
    if version != FORMAT_VERSION:
        raise c.fail("", f"unsupported romap world version {version!r}, this romap reads "
                     f"version {FORMAT_VERSION}")
    seen: dict[str, str] = {}

    def new_id(value: Any, where: str) -> str:
        ident = c.string(value, f"{where}.id")
        if ident in seen:
            raise c.fail(where, f"duplicate id {ident!r} (first in {seen[ident]})")
        seen[ident] = where
        return ident

    hallways = []
    for k, h in enumerate(_list(c, doc, "hallways")):
        where = f"hallways[{k}]"
        axis = c.points([c.get(h, "axis", where)], f"{where}.axis")[0]
        if abs(np.hypot(*axis) - 1.0) > 1e-6:
            raise c.fail(f"{where}.axis", f"must be a unit vector, has length {np.hypot(*axis):g}")
        origin = c.points([c.get(h, "origin", where)], f"{where}.origin")[0]
        frame = HallwayFrame((origin[0], origin[1]), (axis[0], axis[1]),
                             c.number(c.get(h, "width", where), f"{where}.width", minimum=0))
        length = c.number(c.get(h, "length", where), f"{where}.length", minimum=0)
        hallways.append(SimHallway(c.integer(c.get(h, "id", where), f"{where}.id"), frame, length))
    walls = []
    for k, w in enumerate(_list(c, doc, "walls")):
        where = f"walls[{k}]"
        ident = new_id(c.get(w, "id", where), where)
        where = f"{where} {ident!r}"
        pts = c.points(c.get(w, "points", where), f"{where}.points", least=2)
        if np.any(np.hypot(*np.diff(pts, axis=0).T) == 0):
            raise c.fail(f"{where}.points", "two consecutive points are equal (zero-length piece)")
        walls.append(Wall(ident, pts, c.label(c.get(w, "label", where, "W"), f"{where}.label"),
                          _hallway(c, w, where), c.side(c.get(w, "side", where, None),
                                                        f"{where}.side")))
    doors = [_door(c, d, f"doors[{k}]", new_id) for k, d in enumerate(_list(c, doc, "doors"))]
    clutter = []
    for k, item in enumerate(_list(c, doc, "clutter")):
        where = f"clutter[{k}]"
        ident = new_id(c.get(item, "id", where), where)
        where = f"{where} {ident!r}"
        poly = c.points(c.get(item, "polygon", where), f"{where}.polygon", least=3)
        nxt = np.roll(poly, -1, axis=0)
        area = 0.5 * np.sum(poly[:, 0] * nxt[:, 1] - nxt[:, 0] * poly[:, 1])
        if abs(area) < 1e-12:
            raise c.fail(f"{where}.polygon", "has zero area")
        kind = c.string(c.get(item, "kind", where, "other"), f"{where}.kind")
        label = c.label(c.get(item, "label", where, "O"), f"{where}.label")
        clutter.append(Clutter(ident, kind, poly, label))
    traj_raw = c.get(doc, "trajectory", "", [])
    traj = (c.points(traj_raw, "trajectory", width=4, least=0) if traj_raw
            else np.zeros((0, 4)))
    if len(traj) > 1 and np.any(np.diff(traj[:, 0]) <= 0):
        k = int(np.flatnonzero(np.diff(traj[:, 0]) <= 0)[0]) + 1
        raise c.fail(f"trajectory[{k}]", "times must increase")
    seed = doc.get("seed")
    params = c.get(doc, "parameters", "", {})
    if not isinstance(params, dict):
        raise c.fail("parameters", "expected an object of numbers")
    return World(walls=walls, doors=doors, clutter=clutter, hallways=hallways, trajectory=traj,
                 name=str(doc.get("name", "")), style=str(doc.get("style", "")),
                 seed=None if seed is None else c.integer(seed, "seed"),
                 parameters={str(k): c.number(v, f"parameters.{k}") for k, v in params.items()})


def _list(c: _Checker, doc: dict[str, Any], key: str) -> list[Any]:
    value = c.get(doc, key, "", [])
    if not isinstance(value, list):
        raise c.fail(key, f"expected a list, got {type(value).__name__}")
    return value


def _hallway(c: _Checker, obj: Any, where: str) -> int:
    value = c.get(obj, "hallway", where, None)
    return NO_HALLWAY if value is None else c.integer(value, f"{where}.hallway")


def _door(c: _Checker, d: Any, where: str, new_id: Any) -> Door:
    ident = new_id(c.get(d, "id", where), where)
    where = f"{where} {ident!r}"
    start = c.points([c.get(d, "start", where)], f"{where}.start")[0]
    end = c.points([c.get(d, "end", where)], f"{where}.end")[0]
    if np.hypot(*(end - start)) == 0:
        raise c.fail(where, "start and end are equal (zero-width door)")
    outward = c.points([c.get(d, "outward", where)], f"{where}.outward")[0]
    if np.hypot(*outward) < 1e-12:
        raise c.fail(f"{where}.outward", "must not be zero")
    leaves = c.integer(c.get(d, "leaves", where, 1), f"{where}.leaves")
    if leaves not in (1, 2):
        raise c.fail(f"{where}.leaves", f"expected 1 or 2, got {leaves}")
    angles_raw = c.get(d, "open_deg", where, [0.0] * leaves)
    if not isinstance(angles_raw, list) or len(angles_raw) != leaves:
        raise c.fail(f"{where}.open_deg", f"expected a list of {leaves} angle(s), one per leaf")
    angles = tuple(c.number(a, f"{where}.open_deg", minimum=0) for a in angles_raw)
    if any(a > 180 for a in angles):
        raise c.fail(f"{where}.open_deg", "angles must be between 0 and 180 degrees")
    hinge = c.get(d, "hinge", where, "start")
    if hinge not in ("start", "end"):
        raise c.fail(f"{where}.hinge", f"expected 'start' or 'end', got {hinge!r}")
    return Door(ident, (start[0], start[1]), (end[0], end[1]), (outward[0], outward[1]),
                c.number(c.get(d, "depth", where), f"{where}.depth", minimum=0), leaves, angles,
                hinge, _hallway(c, d, where),
                c.side(c.get(d, "side", where, None), f"{where}.side"))
