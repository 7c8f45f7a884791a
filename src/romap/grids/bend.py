"""Floor plans bent along an arc: curved corridors (like Intel's loop) with their truth.

:func:`bend_plan` maps a plan laid out along +x (before any rotation) onto an arc turning left
by ``degrees`` over the corridor's length: the point (x, y) goes to the point at distance
``R - y`` from the arc's centre (0, R), at angle ``x / R`` (R = corridor length / turn). The
corridor centre line keeps its length; walls, truth outlines and the path are subdivided every
``STEP`` m first, so straight walls become polylines that follow the curve. Door leaves, jambs
and furniture are small: their end points and corners are mapped, their directions turned.
"""

from __future__ import annotations

import itertools
from typing import TYPE_CHECKING

import numpy as np

from romap.errors import RomapError
from romap.sim.world import Clutter, Door, Wall, World

if TYPE_CHECKING:
    from romap.grids.floorplan import FloorPlan

#: Walls and outlines are subdivided this finely (m) before bending.
STEP = 1.0


def _subdivide(points: np.ndarray, closed: bool) -> np.ndarray:
    pts = np.asarray(points, float).reshape(-1, 2)
    if closed:
        pts = np.concatenate([pts, pts[:1]])
    out = [pts[:1]]
    for a, b in itertools.pairwise(pts):
        n = max(int(np.ceil(np.hypot(*(b - a)) / STEP)), 1)
        t = (np.arange(1, n + 1) / n)[:, None]
        out.append(a + t * (b - a))
    joined = np.concatenate(out)
    return joined[:-1] if closed else joined


class _Arc:
    """The bending map of one plan: radius and its point / direction transforms."""

    def __init__(self, length: float, degrees: float, max_offset: float) -> None:
        turn = np.deg2rad(degrees)
        self.radius = length / turn
        if self.radius <= max_offset + 1.0:
            raise RomapError(f"a bend of {degrees:g} degrees over {length:.1f} m leaves a radius "
                             f"of {self.radius:.1f} m, too tight for rooms {max_offset:.1f} m "
                             "deep")

    def angle(self, pts: np.ndarray) -> np.ndarray:
        return np.asarray(pts, float).reshape(-1, 2)[:, 0] / self.radius

    def points(self, pts: np.ndarray) -> np.ndarray:
        p = np.asarray(pts, float).reshape(-1, 2)
        phi = self.angle(p)
        rho = self.radius - p[:, 1]
        return np.stack([rho * np.sin(phi), self.radius - rho * np.cos(phi)], axis=1)

    def vector(self, at: np.ndarray, v: np.ndarray) -> tuple[float, float]:
        phi = float(self.angle(at)[0])
        c, s = np.cos(phi), np.sin(phi)
        x, y = float(v[0]), float(v[1])
        return (c * x - s * y, s * x + c * y)


def bend_plan(plan: FloorPlan, degrees: float) -> FloorPlan:
    """The plan bent along an arc turning ``degrees`` over its corridor (see the module)."""
    from romap.grids.floorplan import FloorPlan, TruthDoorway, TruthRegion  # noqa: PLC0415

    w = plan.world
    length = float(w.parameters["corridor_length"])
    all_pts = np.concatenate([np.asarray(x.points, float) for x in w.walls])
    arc = _Arc(length, degrees, float(np.abs(all_pts[:, 1]).max()))

    def tup(p: object) -> tuple[float, float]:
        q = arc.points(np.asarray(p, float))[0]
        return (float(q[0]), float(q[1]))

    walls = [Wall(x.id, arc.points(_subdivide(x.points, closed=False)), x.label) for x in w.walls]
    doors = [Door(d.id, tup(d.start), tup(d.end),
                  arc.vector(np.asarray([d.start]), np.asarray(d.outward)), d.depth, d.leaves,
                  d.open_deg, d.hinge) for d in w.doors]
    clutter = [Clutter(c.id, c.kind, arc.points(c.polygon)) for c in w.clutter]
    traj = w.trajectory
    xy = _subdivide(traj[:, 1:3], closed=False)
    heading = np.arctan2(*np.diff(arc.points(xy), axis=0).T[::-1])
    heading = np.concatenate([heading, heading[-1:]])
    bent_traj = np.column_stack([np.arange(len(xy)) * (traj[1, 0] - traj[0, 0]),
                                 arc.points(xy), heading])
    world = World(walls=walls, doors=doors, clutter=clutter, trajectory=bent_traj,
                  name=w.name, style=w.style, seed=w.seed,
                  parameters={**w.parameters, "bend_deg": float(degrees)})
    regions = [TruthRegion(r.id, r.kind, arc.points(_subdivide(r.outline, closed=True)))
               for r in plan.regions]
    doorways = [TruthDoorway(tup(d.centre), d.width, d.regions) for d in plan.doorways]
    return FloorPlan(world, regions, doorways, plan.wall_thickness)
