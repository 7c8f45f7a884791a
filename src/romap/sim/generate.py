"""Random hallways of a building style, reproducible from a seed.

The hallway is built in its own frame (``u`` along the axis from 0 to its length, ``v`` to the
left) and then rotated and shifted to a random pose in the map frame, since real hallways are not
axis-aligned. Each side is filled from one end to the other with door recesses and crossing
corridors separated by wall runs; clutter is then placed in front of wall runs (people anywhere),
keeping :data:`CLEARANCE` free around the centre line where the robot drives.
"""

from __future__ import annotations

import math

import numpy as np

from romap.errors import RomapError
from romap.labels import Label
from romap.segment_map import LEFT, NO_SIDE, RIGHT, HallwayFrame
from romap.sim.styles import Style, get_style
from romap.sim.world import Clutter, Door, SimHallway, Wall, World

#: Free half-width around the centre line kept clear of clutter (metres): robot + wander.
CLEARANCE = 0.45
#: Robot speed (m/s) and trajectory sample period (s).
SPEED, TRAJECTORY_PERIOD = 0.5, 0.2
#: The robot starts and stops this far from the hallway ends (metres).
END_MARGIN = 1.0
#: Largest sideways wander of the robot from the centre line (metres).
WANDER = 0.08
#: Hallway lengths the verbs accept (metres); longer ones are refused by ``generate_world`` too,
#: so that a typo cannot start a simulation that runs for hours.
MIN_HALLWAY_LENGTH, MAX_HALLWAY_LENGTH = 5.0, 500.0


def check_hallway_length(length: float, what: str = "hallway length") -> float:
    """``length`` if it is a finite number of metres in [5, 500], else a one-line RomapError."""
    if not (isinstance(length, int | float) and math.isfinite(length)
            and MIN_HALLWAY_LENGTH <= length <= MAX_HALLWAY_LENGTH):
        msg = (f"{what} must be between {MIN_HALLWAY_LENGTH:g} and {MAX_HALLWAY_LENGTH:g} "
               f"metres, got {length}")
        raise RomapError(msg)
    return float(length)


def generate_world(style: str | Style = "office", seed: int = 0, **overrides: object) -> World:
    """A random one-hallway world of ``style`` (a name from ``STYLES`` or a Style), seeded.

    Keyword overrides replace style parameters (e.g. ``hallway_length=(20, 20)``); a length
    range reaching beyond :data:`MAX_HALLWAY_LENGTH` or not finite raises :class:`RomapError`.
    """
    st = get_style(style) if isinstance(style, str) else style
    if overrides:
        st = st.with_overrides(**overrides)
    if st.layout == "building":
        from romap.sim.building import generate_building  # noqa: PLC0415  (imports this module)

        return generate_building(st, seed)
    lo, hi = st.hallway_length
    if not (math.isfinite(lo) and math.isfinite(hi) and 0 < lo <= hi <= MAX_HALLWAY_LENGTH):
        msg = (f"style {st.name}: hallway_length must be a range within (0, "
               f"{MAX_HALLWAY_LENGTH:g}] metres, got {st.hallway_length}")
        raise RomapError(msg)
    rng = np.random.default_rng(seed)
    width = float(rng.uniform(*st.hallway_width))
    length = float(rng.uniform(*st.hallway_length))
    b = _Builder(st, rng, width, length)
    for side in (LEFT, RIGHT):
        b.fill_side(side)
    b.place_clutter()
    if st.end_walls:
        for k, u in enumerate((0.0, length)):
            b.wall([(u, -width / 2), (u, width / 2)], Label.OTHER, NO_SIDE, f"end-{k}")
    traj = b.trajectory()
    # Random pose of the hallway in the map frame.
    angle = float(rng.uniform(-np.pi, np.pi))
    shift = rng.uniform(-20.0, 20.0, size=2)
    to_map = _Transform(angle, shift)
    return World(
        walls=[Wall(w.id, to_map.points(w.points), w.label, 0, w.side) for w in b.walls],
        doors=[to_map.door(d) for d in b.doors],
        clutter=[Clutter(c.id, c.kind, to_map.points(c.polygon)) for c in b.clutter],
        hallways=[SimHallway(0, HallwayFrame(tuple(to_map.points([(0.0, 0.0)])[0]),
                                             (float(np.cos(angle)), float(np.sin(angle))),
                                             width), length)],
        trajectory=to_map.poses(traj),
        name=f"{st.name}-{seed}",
        style=st.name,
        seed=seed,
        parameters={"hallway_width": width, "hallway_length": length, "rotation": angle,
                    "shift_x": float(shift[0]), "shift_y": float(shift[1])},
    )


class _Transform:
    """Rotation by ``angle`` then translation by ``shift``, hallway frame to map frame."""

    def __init__(self, angle: float, shift: np.ndarray) -> None:
        c, s = np.cos(angle), np.sin(angle)
        self.rot = np.array([[c, -s], [s, c]])
        self.angle, self.shift = angle, np.asarray(shift, float)

    def points(self, pts: object) -> np.ndarray:
        return np.asarray(pts, float).reshape(-1, 2) @ self.rot.T + self.shift

    def vector(self, vec: tuple[float, float]) -> tuple[float, float]:
        x, y = self.rot @ np.asarray(vec, float)
        return (float(x), float(y))

    def door(self, d: Door) -> Door:
        p = self.points([d.start, d.end])
        return Door(d.id, (float(p[0, 0]), float(p[0, 1])), (float(p[1, 0]), float(p[1, 1])),
                    self.vector(d.outward), d.depth, d.leaves, d.open_deg, d.hinge, 0, d.side)

    def poses(self, traj: np.ndarray) -> np.ndarray:
        out = traj.copy()
        out[:, 1:3] = self.points(traj[:, 1:3])
        out[:, 3] = np.angle(np.exp(1j * (traj[:, 3] + self.angle)))
        return out


class _Builder:
    """Accumulates the objects of one hallway in its own (u, v) frame."""

    def __init__(self, st: Style, rng: np.random.Generator, width: float, length: float) -> None:
        self.st, self.rng, self.width, self.length = st, rng, width, length
        self.walls: list[Wall] = []
        self.doors: list[Door] = []
        self.clutter: list[Clutter] = []
        self.free: dict[int, list[tuple[float, float]]] = {LEFT: [], RIGHT: []}

    def u(self, r: tuple[float, float]) -> float:
        return float(self.rng.uniform(*r))

    def wall(self, pts: list[tuple[float, float]], label: Label, side: int, name: str) -> None:
        self.walls.append(Wall(f"wall-{len(self.walls)}-{name}", np.array(pts, float), label,
                               0, side))

    def fill_side(self, side: int) -> None:
        """Door recesses and crossings along one side, wall runs between them."""
        st, v_wall = self.st, side * self.width / 2
        start = 0.0
        u = self.u((0.3, 1.0)) * self.u(st.wall_between_doors)
        p_cross = st.crossings_per_10m * 0.45  # per feature; features are ~4.5 m apart
        while True:
            if self.rng.random() < p_cross:
                w = self.u(st.crossing_width)
                if u + w > self.length - 0.5:
                    break
                self._run(side, start, u)
                deep = self.u((2.0, 4.0))
                for k, uc in enumerate((u, u + w)):
                    self.wall([(uc, v_wall), (uc, v_wall + side * deep)], Label.OTHER, side,
                              f"crossing-{k}")
                start = u = u + w
                u += self.u(st.wall_between_doors)
                continue
            double = self.rng.random() < st.double_share
            w = self.u(st.double_door_width if double else st.door_width)
            if u + w > self.length - 0.3:
                break
            self._run(side, start, u)
            self._door(side, u, w, double)
            start = u = u + w
            gap = st.pair_gap if self.rng.random() < st.pair_share else st.wall_between_doors
            u += self.u(gap)
        self._run(side, start, self.length)

    def _run(self, side: int, u0: float, u1: float) -> None:
        if u1 - u0 > 1e-6:
            v = side * self.width / 2
            self.wall([(u0, v), (u1, v)], Label.WALL, side, "side")
            self.free[side].append((u0, u1))

    def _door(self, side: int, u0: float, w: float, double: bool) -> None:
        st, rng = self.st, self.rng
        depth = self.u(st.double_recess_depth if double else st.recess_depth)
        leaves = 2 if double else 1
        angles = [0.0] * leaves
        if rng.random() < st.open_share:
            opened = rng.random(leaves) < 0.75
            opened[rng.integers(leaves)] = True
            angles = [self.u(st.open_angle) if o else 0.0 for o in opened]
        v = side * self.width / 2
        door = Door(f"door-{len(self.doors)}", (u0, v), (u0 + w, v), (0.0, float(side)), depth,
                    leaves, tuple(angles), "start" if rng.random() < 0.5 else "end", 0, side)
        self.doors.append(door)
        if door.is_open:  # a room behind it, seen through the doorway
            vb, vr = v + side * depth, v + side * (depth + self.u(st.room_depth))
            a, c = u0 - self.u((0.2, 1.5)), u0 + w + self.u((0.2, 1.5))
            self.wall([(a, vb), (a, vr), (c, vr), (c, vb)], Label.OTHER, side, "room")

    def place_clutter(self) -> None:
        st, rng = self.st, self.rng
        count = rng.poisson(st.clutter_per_10m * self.length / 10.0)
        kinds = list(st.clutter_mix)
        weights = np.array([st.clutter_mix[k] for k in kinds], float)
        used: dict[int, list[tuple[float, float]]] = {LEFT: [], RIGHT: []}
        room = self.width / 2 - CLEARANCE
        for _ in range(count):
            kind = kinds[rng.choice(len(kinds), p=weights / weights.sum())]
            if kind == "person":
                self._person()
                continue
            if room < 0.1:
                continue
            if kind == "box":
                along, deep = self.u((0.3, 0.6)), min(self.u((0.3, 0.5)), room)
            elif kind == "bin":
                along = deep = min(self.u((0.3, 0.5)), room)
            else:
                along, deep = self.u((0.8, 2.5)), min(self.u((0.4, 0.6)), room)
            side = LEFT if rng.random() < 0.5 else RIGHT
            spot = self._spot(side, along, used[side])
            if spot is None:
                continue
            used[side].append((spot, spot + along))
            v_out = self.width / 2 - self.u((0.0, 0.05))
            v_in = v_out - deep
            if kind == "bin":
                poly = _ellipse(spot + along / 2, side * (v_out + v_in) / 2, along / 2,
                                deep / 2, rot=0.0, k=8)
            else:
                poly = np.array([(spot, v_in), (spot + along, v_in), (spot + along, v_out),
                                 (spot, v_out)]) * np.array([1.0, side])
            self.clutter.append(Clutter(f"clutter-{len(self.clutter)}-{kind}", kind, poly))

    def _spot(self, side: int, along: float, used: list[tuple[float, float]]) -> float | None:
        runs = [(a, b) for a, b in self.free[side] if b - a >= along + 0.2]
        for _ in range(20):
            if not runs:
                return None
            a, b = runs[self.rng.integers(len(runs))]
            u0 = float(self.rng.uniform(a + 0.1, b - 0.1 - along))
            if all(u0 + along + 0.1 < x or u0 > y + 0.1 for x, y in used):
                return u0
        return None

    def _person(self) -> None:
        half = self.width / 2
        lo, hi = CLEARANCE + 0.15, half - 0.2
        if hi <= lo:
            return
        v = float(self.rng.uniform(lo, hi)) * (1 if self.rng.random() < 0.5 else -1)
        u = float(self.rng.uniform(END_MARGIN, self.length - END_MARGIN))
        poly = _ellipse(u, v, 0.25, 0.15, rot=float(self.rng.uniform(0, np.pi)), k=10)
        self.clutter.append(Clutter(f"clutter-{len(self.clutter)}-person", "person", poly))

    def trajectory(self) -> np.ndarray:
        """(T, 4) ``t, u, v, heading`` along the centre line with a gentle sideways wander."""
        u0, u1 = END_MARGIN, self.length - END_MARGIN
        n = max(int(np.ceil((u1 - u0) / (SPEED * TRAJECTORY_PERIOD))), 1) + 1
        u = np.linspace(u0, u1, n)
        waves = self.rng.uniform(4.0, 12.0, size=2)
        phases = self.rng.uniform(0, 2 * np.pi, size=2)
        v = 0.5 * WANDER * (np.sin(2 * np.pi * u / waves[0] + phases[0])
                            + np.sin(2 * np.pi * u / waves[1] + phases[1]))
        heading = np.arctan2(np.gradient(v, u), 1.0)
        t = (u - u0) / SPEED
        return np.stack([t, u, v, heading], axis=1)


def _ellipse(cu: float, cv: float, a: float, b: float, *, rot: float, k: int) -> np.ndarray:
    """A k-gon approximating an ellipse with half-axes a, b rotated by ``rot``."""
    t = np.linspace(0, 2 * np.pi, k, endpoint=False)
    x, y = a * np.cos(t), b * np.sin(t)
    c, s = np.cos(rot), np.sin(rot)
    return np.stack([cu + c * x - s * y, cv + s * x + c * y], axis=1)
