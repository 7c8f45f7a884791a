"""Strict reader of the world JSON file (``"format": "romap-world"``, version 1).

Every problem raises one :class:`~romap.errors.InputError` naming the file, the line on which the
offending JSON object starts, the object (``doors[3] 'door-3'``) and what was wrong: syntax
errors, unknown or missing keys (a typo such as ``"door"`` must not silently give a world without
doors), numbers that are not finite or beyond :data:`~romap.io.records.MAX_COORDINATE`, hallways
of zero width, duplicated ids and walls or doors in hallways the file does not define. The
decoder (:func:`romap.io.json_lines.loads_located`) also turns deep nesting and integers too long
to convert into such errors. The layout is documented in ``docs/simulator.md``.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np

from romap.errors import InputError
from romap.io.atomic import read_text
from romap.io.json_lines import DuplicateKeyError, JsonSyntaxError, LocatedDict, loads_located
from romap.io.records import MAX_COORDINATE, MAX_COUNT, to_float
from romap.labels import Label
from romap.segment_map import LEFT, NO_HALLWAY, NO_SIDE, RIGHT, HallwayFrame
from romap.sim.world import Clutter, Door, SimHallway, Wall, World

FORMAT_NAME = "romap-world"
FORMAT_VERSION = 1
SIDES = {"left": LEFT, "right": RIGHT, None: NO_SIDE}
#: Known keys of each object (first tuple) and the required ones (second tuple).
KEYS = {
    "the world object": (("format", "version", "name", "style", "seed", "units", "frame",
                          "parameters", "hallways", "walls", "doors", "clutter", "trajectory"),
                         ("format", "version")),
    "hallway": (("id", "origin", "axis", "width", "length"),
                ("id", "origin", "axis", "width", "length")),
    "wall": (("id", "points", "label", "hallway", "side"), ("id", "points")),
    "door": (("id", "start", "end", "outward", "depth", "leaves", "open_deg", "hinge", "hallway",
              "side"), ("id", "start", "end", "outward", "depth")),
    "clutter": (("id", "kind", "polygon", "label"), ("id", "polygon")),
}


def read_world(path: str | Path) -> World:
    """Read and validate a world JSON file."""
    return parse_world(read_text(path), path)


class _Checker:
    """Typed accessors raising one-line InputErrors at the line of the current object."""

    def __init__(self, path: str | Path | None) -> None:
        self.path = path
        self.line: int | None = None

    def fail(self, where: str, reason: str) -> InputError:
        return InputError(self.path, f"{where}: {reason}" if where else reason, self.line)

    def enter(self, obj: Any, kind: str, where: str) -> LocatedDict:
        """Check that ``obj`` is an object with only known keys and all required ones."""
        if not isinstance(obj, LocatedDict):
            raise self.fail(where, f"expected an object, got {_show(obj)}")
        self.line = obj.line
        known, required = KEYS[kind]
        for key in obj:
            if key not in known:
                raise self.fail(where, f"unknown key {key!r} in {kind}, expected some of "
                                f"{', '.join(known)}")
        for key in required:
            if key not in obj:
                raise self.fail(where, f"missing key {key!r}")
        return obj

    def number(self, value: Any, where: str, *, minimum: float | None = None,
               positive: bool = False, bound: float | None = MAX_COORDINATE) -> float:
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise self.fail(where, f"expected a number, got {_show(value)}")
        x = to_float(value)
        if not math.isfinite(x):
            raise self.fail(where, f"expected a finite number, got {_show(value)}")
        if bound is not None and abs(x) > bound:
            raise self.fail(where, f"must be at most {bound:g} in magnitude, got {x:g}")
        if minimum is not None and x < minimum:
            raise self.fail(where, f"must be at least {minimum:g}, got {x!r}")
        if positive and x <= 0:
            raise self.fail(where, f"must be positive, got {x!r}")
        return x

    def integer(self, value: Any, where: str, *, lo: int = 0, hi: int = MAX_COUNT) -> int:
        if isinstance(value, bool) or not isinstance(value, int) or not lo <= value < hi:
            raise self.fail(where, f"expected an integer in [{lo}, {hi}), got {_show(value)}")
        return value

    def points(self, value: Any, where: str, *, least: int = 1) -> np.ndarray:
        if not isinstance(value, list) or len(value) < least:
            raise self.fail(where, f"expected a list of at least {least} [x, y] points")
        return np.array([self.point(row, f"{where}[{k}]") for k, row in enumerate(value)],
                        float).reshape(-1, 2)

    def point(self, value: Any, where: str) -> tuple[float, float]:
        if not isinstance(value, list) or len(value) != 2:
            raise self.fail(where, f"expected [x, y] (two numbers), got {_show(value)}")
        return self.number(value[0], where), self.number(value[1], where)

    def label(self, value: Any, where: str) -> Label:
        if isinstance(value, str) and value in ("W", "D", "O"):
            return Label.from_code(value)
        raise self.fail(where, f"unknown label {_show(value)}, expected W, D or O")

    def side(self, value: Any, where: str) -> int:
        if not (value is None or isinstance(value, str)) or value not in SIDES:
            raise self.fail(where, f"unknown side {_show(value)}, expected 'left', 'right' or "
                            "null")
        return SIDES[value]

    def string(self, value: Any, where: str, *, empty: bool = False) -> str:
        if not isinstance(value, str) or not (value or empty):
            raise self.fail(where, f"expected a {'' if empty else 'non-empty '}string, got "
                            f"{_show(value)}")
        return value

    def items(self, doc: LocatedDict, key: str) -> list[Any]:
        self.line = doc.line
        value = doc.get(key, [])
        if not isinstance(value, list):
            raise self.fail(key, f"expected a list, got {_show(value)}")
        return value


def _show(value: Any) -> str:
    """A short description of a JSON value for error messages (never a huge dump)."""
    if isinstance(value, dict):
        return "an object"
    if isinstance(value, list):
        return f"a list of {len(value)}"
    if isinstance(value, int) and not isinstance(value, bool) and abs(value) > 10**15:
        return f"an integer of {len(str(abs(value)))} digits"
    text = repr(value)
    return text if len(text) <= 40 else text[:37] + "..."


def parse_world(text: str, path: str | Path | None = None) -> World:
    """Parse and validate world JSON text (see :func:`read_world`)."""
    try:
        doc = loads_located(text)
    except JsonSyntaxError as err:
        raise InputError(path, f"invalid JSON: {err.reason.removeprefix('not valid JSON: ')}",
                         err.line) from None
    except DuplicateKeyError as err:
        raise InputError(path, f"duplicate key {err.key!r} in object", err.line) from None
    c = _Checker(path)
    if not isinstance(doc, LocatedDict) or doc.get("format") != FORMAT_NAME:
        raise c.fail("", f"not a romap world file (expected \"format\": \"{FORMAT_NAME}\")")
    c.line = doc.line
    version = doc.get("version")
    if not isinstance(version, int) or isinstance(version, bool) or version != FORMAT_VERSION:
        raise c.fail("", f"unsupported romap world version {_show(version)}, this romap reads "
                     f"version {FORMAT_VERSION}")
    c.enter(doc, "the world object", "")
    meta = {key: c.string(doc.get(key, default), key, empty=True)
            for key, default in (("name", ""), ("style", ""), ("units", "m"), ("frame", "map"))}
    if meta["units"] != "m":
        raise c.fail("units", f"unsupported units {meta['units']!r}, expected 'm' (metres)")
    seed = doc.get("seed")
    if seed is not None:
        seed = c.integer(seed, "seed", lo=-MAX_COUNT)
    params = doc.get("parameters", {})
    if not isinstance(params, dict):
        raise c.fail("parameters", f"expected an object of numbers, got {_show(params)}")
    parameters = {k: c.number(v, f"parameters.{k}", bound=None) for k, v in params.items()}
    hallways = _hallways(c, doc)
    known = {h.id for h in hallways}
    seen: dict[str, str] = {}

    def new_id(obj: LocatedDict, where: str, kind: str) -> tuple[str, str]:
        ident = c.string(obj["id"], f"{where}.id")
        if ident in seen:
            raise c.fail(where, f"duplicate id {ident!r} (first in {seen[ident]})")
        seen[ident] = where
        where = f"{where} {ident!r}"
        if "hallway" in obj and obj["hallway"] is not None:
            h = c.integer(obj["hallway"], f"{where}.hallway")
            if h not in known:
                raise c.fail(f"{where}.hallway", f"{kind} in hallway {h}, which \"hallways\" "
                             "does not define")
        return ident, where

    walls = [_wall(c, w, f"walls[{k}]", new_id) for k, w in enumerate(c.items(doc, "walls"))]
    doors = [_door(c, d, f"doors[{k}]", new_id) for k, d in enumerate(c.items(doc, "doors"))]
    clutter = [_clutter(c, item, f"clutter[{k}]", new_id)
               for k, item in enumerate(c.items(doc, "clutter"))]
    return World(walls=walls, doors=doors, clutter=clutter, hallways=hallways,
                 trajectory=_trajectory(c, doc), name=meta["name"], style=meta["style"],
                 seed=seed, parameters=parameters)


def _hallways(c: _Checker, doc: LocatedDict) -> list[SimHallway]:
    hallways: dict[int, SimHallway] = {}
    for k, item in enumerate(c.items(doc, "hallways")):
        where = f"hallways[{k}]"
        h = c.enter(item, "hallway", where)
        ident = c.integer(h["id"], f"{where}.id")
        if ident in hallways:
            raise c.fail(f"{where}.id", f"duplicate hallway id {ident}")
        axis = c.point(h["axis"], f"{where}.axis")
        norm = math.hypot(*axis)
        if abs(norm - 1.0) > 1e-6:
            raise c.fail(f"{where}.axis", f"must be a unit vector, has length {norm:g}")
        width = c.number(h["width"], f"{where}.width", positive=True)
        length = c.number(h["length"], f"{where}.length", positive=True)
        frame = HallwayFrame(c.point(h["origin"], f"{where}.origin"), axis, width)
        hallways[ident] = SimHallway(ident, frame, length)
    return list(hallways.values())


def _hallway_and_side(c: _Checker, obj: LocatedDict, where: str) -> tuple[int, int]:
    value = obj.get("hallway")
    hallway = NO_HALLWAY if value is None else int(value)  # checked by new_id
    return hallway, c.side(obj.get("side"), f"{where}.side")


def _wall(c: _Checker, w: Any, where: str, new_id: Any) -> Wall:
    w = c.enter(w, "wall", where)
    ident, where = new_id(w, where, "wall")
    pts = c.points(w["points"], f"{where}.points", least=2)
    if np.any(np.hypot(*np.diff(pts, axis=0).T) == 0):
        raise c.fail(f"{where}.points", "two consecutive points are equal (zero-length piece)")
    label = c.label(w.get("label", "W"), f"{where}.label")
    return Wall(ident, pts, label, *_hallway_and_side(c, w, where))


def _clutter(c: _Checker, item: Any, where: str, new_id: Any) -> Clutter:
    item = c.enter(item, "clutter", where)
    ident, where = new_id(item, where, "clutter")
    poly = c.points(item["polygon"], f"{where}.polygon", least=3)
    nxt = np.roll(poly, -1, axis=0)
    area = 0.5 * np.sum(poly[:, 0] * nxt[:, 1] - nxt[:, 0] * poly[:, 1])
    if abs(area) < 1e-12:
        raise c.fail(f"{where}.polygon", "has zero area")
    kind = c.string(item.get("kind", "other"), f"{where}.kind")
    return Clutter(ident, kind, poly, c.label(item.get("label", "O"), f"{where}.label"))


def _door(c: _Checker, d: Any, where: str, new_id: Any) -> Door:
    d = c.enter(d, "door", where)
    ident, where = new_id(d, where, "door")
    start, end = c.point(d["start"], f"{where}.start"), c.point(d["end"], f"{where}.end")
    if start == end:
        raise c.fail(where, "start and end are equal (zero-width door)")
    outward = c.point(d["outward"], f"{where}.outward")
    if math.hypot(*outward) < 1e-12:
        raise c.fail(f"{where}.outward", "must not be zero")
    leaves = d.get("leaves", 1)
    if leaves not in (1, 2) or isinstance(leaves, bool | float):
        raise c.fail(f"{where}.leaves", f"expected 1 or 2, got {_show(leaves)}")
    angles_raw = d.get("open_deg", [0.0] * leaves)
    if not isinstance(angles_raw, list) or len(angles_raw) != leaves:
        raise c.fail(f"{where}.open_deg", f"expected a list of {leaves} angle(s), one per leaf")
    angles = tuple(c.number(a, f"{where}.open_deg", minimum=0) for a in angles_raw)
    if any(a > 180 for a in angles):
        raise c.fail(f"{where}.open_deg", "angles must be between 0 and 180 degrees")
    hinge = d.get("hinge", "start")
    if hinge not in ("start", "end"):
        raise c.fail(f"{where}.hinge", f"expected 'start' or 'end', got {_show(hinge)}")
    depth = c.number(d["depth"], f"{where}.depth", minimum=0)
    return Door(ident, start, end, outward, depth, leaves, angles, hinge,
                *_hallway_and_side(c, d, where))


def _trajectory(c: _Checker, doc: LocatedDict) -> np.ndarray:
    c.line = doc.line
    rows = doc.get("trajectory", [])
    if not isinstance(rows, list):
        raise c.fail("trajectory", f"expected a list of [t, x, y, theta] rows, got {_show(rows)}")
    traj = np.zeros((len(rows), 4))
    for k, row in enumerate(rows):
        where = f"trajectory[{k}]"
        if not isinstance(row, list) or len(row) != 4:
            raise c.fail(where, f"expected [t, x, y, theta] (four numbers), got {_show(row)}")
        t, theta = (c.number(row[i], where, bound=None) for i in (0, 3))
        traj[k] = (t, *c.point(row[1:3], where), theta)
        if k and traj[k, 0] <= traj[k - 1, 0]:
            raise c.fail(where, "times must increase")
    return traj
