"""Random floor plans with their truth: corridors, rooms and halls with doorways and furniture.

A floor plan is a simulator :class:`~romap.sim.world.World` (walls as centre lines, open doors,
furniture as clutter, a path along the corridor) together with its truth for room segmentation:
every room, hall and corridor as a polygon of its free interior, and every doorway (centre,
width, the two regions it joins). :func:`romap.grids.render.render_floorplan` rasterises it into
the occupancy grid a SLAM system would save.

Layout (in the building's frame, then rotated by ``rotation``): a corridor along x, rooms on both
sides in rows, each reached through an open door in the corridor wall, some also joined to their
neighbour by a door in the wall between them; styles add a hall at the corridor's end (wide
opening, furniture in groups). Walls are ``wall_thickness`` thick about their centre lines.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass, field

import numpy as np

from romap.errors import RomapError
from romap.labels import Label
from romap.sim.world import Clutter, Door, Wall, World

Range = tuple[float, float]


@dataclass(frozen=True)
class PlanStyle:
    """Parameter ranges of a floor plan (metres, degrees, probabilities, counts)."""

    name: str
    corridor_width: Range = (1.6, 2.4)
    corridor_length: Range = (20.0, 40.0)
    room_width: Range = (2.8, 5.0)
    room_depth: Range = (3.0, 5.5)
    door_width: Range = (0.8, 1.0)
    wall_thickness: Range = (0.1, 0.2)
    inner_door_share: float = 0.2   #: chance that a room also has a door to its neighbour
    furniture_per_room: Range = (1, 4)
    hall: bool = False              #: a hall at the corridor's far end
    hall_size: Range = (8.0, 12.0)
    bend: Range = (0.0, 0.0)        #: the corridor turns this much along its length (degrees)


PLAN_STYLES: dict[str, PlanStyle] = {
    "offices": PlanStyle("offices"),
    "labs": PlanStyle("labs", corridor_width=(2.4, 3.6), room_width=(5.0, 8.0),
                      room_depth=(5.0, 8.0), door_width=(0.9, 1.8), furniture_per_room=(3, 8),
                      inner_door_share=0.35),
    "hall": PlanStyle("hall", corridor_length=(15.0, 30.0), hall=True, furniture_per_room=(2, 5)),
    "curved": PlanStyle("curved", corridor_length=(25.0, 40.0), bend=(45.0, 100.0)),
}


@dataclass(frozen=True)
class TruthRegion:
    """A true region: id, kind (``hallway``, ``room``, ``hall``) and its free interior polygon."""

    id: int
    kind: str
    outline: np.ndarray


@dataclass(frozen=True)
class TruthDoorway:
    """A true doorway: centre on the wall line (m), clear width (m), the two region ids."""

    centre: tuple[float, float]
    width: float
    regions: tuple[int, int]


@dataclass
class FloorPlan:
    """A world with its truth regions and doorways, and the wall thickness to draw it with."""

    world: World
    regions: list[TruthRegion] = field(default_factory=list)
    doorways: list[TruthDoorway] = field(default_factory=list)
    wall_thickness: float = 0.15


class _Plan:
    """Accumulates walls, doors, furniture and truth in the building's frame."""

    def __init__(self, st: PlanStyle, rng: np.random.Generator) -> None:
        self.st, self.rng = st, rng
        self.t = float(rng.uniform(*st.wall_thickness))
        self.walls: list[Wall] = []
        self.doors: list[Door] = []
        self.clutter: list[Clutter] = []
        self.regions: list[TruthRegion] = []
        self.doorways: list[TruthDoorway] = []

    def u(self, r: Range) -> float:
        return float(self.rng.uniform(*r))

    def wall(self, a: tuple[float, float], b: tuple[float, float],
             gaps: list[tuple[float, float]] = ()) -> None:  # type: ignore[assignment]
        """A straight wall from a to b with door gaps given as (from, to) along it (m)."""
        pa, pb = np.asarray(a, float), np.asarray(b, float)
        length = float(np.hypot(*(pb - pa)))
        u = (pb - pa) / length
        pos = 0.0
        for g0, g1 in sorted(gaps):
            if g0 > pos:
                self._add_wall(pa + pos * u, pa + g0 * u)
            pos = g1
        if pos < length:
            self._add_wall(pa + pos * u, pb)

    def _add_wall(self, a: np.ndarray, b: np.ndarray) -> None:
        self.walls.append(Wall(f"wall-{len(self.walls)}", np.array([a, b]), Label.WALL))

    def region(self, kind: str, x0: float, y0: float, x1: float, y1: float) -> int:
        """A rectangular region between wall centre lines; its free interior is inset t/2."""
        h = self.t / 2
        outline = np.array([(x0 + h, y0 + h), (x1 - h, y0 + h), (x1 - h, y1 - h), (x0 + h, y1 - h)])
        self.regions.append(TruthRegion(len(self.regions), kind, outline))
        return len(self.regions) - 1

    def door(self, on: np.ndarray, along: np.ndarray, into: np.ndarray, width: float,
             regions: tuple[int, int]) -> None:
        """An open door centred at ``on`` on a wall running ``along``, swinging ``into`` a room."""
        face = on + into * self.t / 2
        start, end = face - along * width / 2, face + along * width / 2
        angle = self.u((70.0, 100.0))
        self.doors.append(Door(f"door-{len(self.doors)}", tuple(start), tuple(end), tuple(into),
                               0.0, 1, (angle,), "start"))
        self.doorways.append(TruthDoorway((float(on[0]), float(on[1])), width, regions))

    def furniture(self, region: int, n: int, keep_clear: list[np.ndarray]) -> None:
        """``n`` tables, cupboards and chairs inside a region, clear of its doors."""
        outline = self.regions[region].outline
        lo, hi = outline.min(axis=0), outline.max(axis=0)
        for _ in range(n):
            kind = str(self.rng.choice(["table", "cupboard", "chair"], p=[0.45, 0.25, 0.3]))
            w, d = {"table": ((0.8, 1.8), (0.6, 0.9)), "cupboard": ((0.6, 1.2), (0.4, 0.6)),
                    "chair": ((0.4, 0.5), (0.4, 0.5))}[kind]
            size = np.array([self.u(w), self.u(d)])[:: 1 if self.rng.random() < 0.5 else -1]
            room = hi - lo - size - 0.1
            if np.any(room <= 0):
                continue
            corner = lo + 0.05 + self.rng.random(2) * room
            if kind == "cupboard":  # against a wall
                axis = int(self.rng.integers(2))
                corner[axis] = lo[axis] if self.rng.random() < 0.5 else hi[axis] - size[axis]
            centre = corner + size / 2
            if any(np.hypot(*(centre - c)) < 1.3 + size.max() / 2 for c in keep_clear):
                continue
            dx, dy = np.array([size[0], 0.0]), np.array([0.0, size[1]])
            poly = np.array([corner, corner + dx, corner + size, corner + dy])
            self.clutter.append(Clutter(f"{kind}-{len(self.clutter)}", kind, poly))


def _rooms_along(p: _Plan, length: float, y_wall: float, depth: float, *, side: int,
                 corridor: int) -> list[np.ndarray]:
    """A row of rooms on one side of the corridor (side +1 above, -1 below); door centres."""
    xs = [0.0]
    while length - xs[-1] > p.st.room_width[1]:
        xs.append(xs[-1] + p.u(p.st.room_width))
    xs[-1] = length
    y_far = y_wall + side * depth
    gaps, doors = [], []
    prev_room = -1
    for x0, x1 in itertools.pairwise(xs):
        room = p.region("room", x0, min(y_wall, y_far), x1, max(y_wall, y_far))
        width = min(p.u(p.st.door_width), x1 - x0 - 0.6 - p.t)
        cx = p.u((x0 + p.t + 0.3 + width / 2, x1 - p.t - 0.3 - width / 2))
        gaps.append((cx - width / 2, cx + width / 2))
        p.door(np.array([cx, y_wall]), np.array([1.0, 0.0]), np.array([0.0, side]), width,
               (corridor, room))
        doors.append(np.array([cx, y_wall]))
        if x0 > 0:
            inner_gaps = []
            if prev_room >= 0 and p.rng.random() < p.st.inner_door_share:
                w2 = min(p.u(p.st.door_width), 0.5 * depth)
                cy = y_wall + side * p.u((p.t + 0.3 + w2 / 2, depth - p.t - 0.3 - w2 / 2))
                inner_gaps.append((abs(cy - y_wall) - w2 / 2, abs(cy - y_wall) + w2 / 2))
                p.door(np.array([x0, cy]), np.array([0.0, side]), np.array([1.0, 0.0]), w2,
                       (prev_room, room))
                doors.append(np.array([x0, cy]))
            p.wall((x0, y_wall), (x0, y_far), inner_gaps)
        prev_room = room
    p.wall((0.0, y_wall), (length, y_wall), gaps)
    p.wall((0.0, y_far), (length, y_far))
    p.wall((0.0, y_wall), (0.0, y_far))
    p.wall((length, y_wall), (length, y_far))
    return doors


def generate_floorplan(style: str = "offices", seed: int = 0, rotation: float = 0.0) -> FloorPlan:
    """A random floor plan of ``style`` (:data:`PLAN_STYLES`), seeded; ``rotation`` in degrees."""
    if style not in PLAN_STYLES:
        msg = f"unknown floor-plan style {style!r}, expected one of {', '.join(PLAN_STYLES)}"
        raise RomapError(msg)
    st = PLAN_STYLES[style]
    rng = np.random.default_rng(seed)
    p = _Plan(st, rng)
    length, width = p.u(st.corridor_length), p.u(st.corridor_width)
    corridor = p.region("hallway", 0.0, -width / 2, length, width / 2)
    doors = _rooms_along(p, length, width / 2, p.u(st.room_depth), side=1, corridor=corridor)
    doors += _rooms_along(p, length, -width / 2, p.u(st.room_depth), side=-1,
                          corridor=corridor)
    end_gaps: list[tuple[float, float]] = []
    x_end = length
    if st.hall:
        size = p.u(st.hall_size)
        hall = p.region("hall", length, -size / 2, length + size, size / 2)
        opening = min(width - 0.2, p.u((1.2, 2.4)))
        end_gaps = [(size / 2 - opening / 2, size / 2 + opening / 2)]
        p.doorways.append(TruthDoorway((length, 0.0), opening, (corridor, hall)))
        doors.append(np.array([length, 0.0]))
        p.wall((length, -size / 2), (length, size / 2), end_gaps)
        p.wall((length, -size / 2), (length + size, -size / 2))
        p.wall((length + size, -size / 2), (length + size, size / 2))
        p.wall((length + size, size / 2), (length, size / 2))
        p.furniture(hall, int(rng.integers(6, 14)), doors)
        x_end = length + size
    else:
        p.wall((length, -width / 2), (length, width / 2))
    p.wall((0.0, -width / 2), (0.0, width / 2))
    for region in p.regions:
        if region.kind == "room":
            lo, hi = st.furniture_per_room
            p.furniture(region.id, int(rng.integers(int(lo), int(hi) + 1)), doors)
    xs = np.arange(1.0, x_end - 1.0, 0.25)
    trajectory = np.stack([np.arange(len(xs)) * 0.5, xs, np.zeros_like(xs), np.zeros_like(xs)], 1)
    plan = FloorPlan(World(walls=p.walls, doors=p.doors, clutter=p.clutter,
                           trajectory=trajectory, name=f"{style}-{seed}", style=style, seed=seed,
                           parameters={"corridor_width": width, "corridor_length": length}),
                     p.regions, p.doorways, p.t)
    if st.bend[1] > 0:  # drawn last: the other styles' plans stay as they were
        from romap.grids.bend import bend_plan  # noqa: PLC0415

        plan = bend_plan(plan, p.u(st.bend))
    return rotate_plan(plan, rotation) if rotation else plan


def rotate_plan(plan: FloorPlan, degrees: float) -> FloorPlan:
    """The same plan turned by ``degrees`` about the map origin."""
    a = np.deg2rad(degrees)
    rot = np.array([[np.cos(a), -np.sin(a)], [np.sin(a), np.cos(a)]])

    def pts(x: object) -> np.ndarray:
        return np.asarray(x, float).reshape(-1, 2) @ rot.T

    def tup(x: object) -> tuple[float, float]:
        q = pts(x)[0]
        return (float(q[0]), float(q[1]))

    w = plan.world
    traj = w.trajectory.copy()
    traj[:, 1:3] = pts(traj[:, 1:3])
    traj[:, 3] += a
    world = World(walls=[Wall(x.id, pts(x.points), x.label) for x in w.walls],
                  doors=[Door(d.id, tup(d.start), tup(d.end), tuple(rot @ np.asarray(d.outward)),
                              d.depth, d.leaves, d.open_deg, d.hinge) for d in w.doors],
                  clutter=[Clutter(c.id, c.kind, pts(c.polygon)) for c in w.clutter],
                  trajectory=traj, name=w.name, style=w.style, seed=w.seed,
                  parameters={**w.parameters, "rotation_deg": float(degrees)})
    return FloorPlan(world, [TruthRegion(r.id, r.kind, pts(r.outline)) for r in plan.regions],
                     [TruthDoorway(tup(d.centre), d.width, d.regions) for d in plan.doorways],
                     plan.wall_thickness)
