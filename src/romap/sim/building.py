"""A random whole building: corridors at T and L junctions, a bend, rooms, a hall with clutter.

Laid out in a local frame, then rotated and shifted at random like the hallway styles:

* corridor A along +x (1.8-2.4 m wide, 45-55 m long);
* corridor B, 5-6 m wide and 14-18 m long, leaving A's upper side at a T junction and opening
  into a hall (12-16 x 9-12 m) with 19-25 boxes and pieces of furniture standing in it;
* corridor C leaving A's far end at an L junction, 1.6-2.0 m wide, with a bend of 12-20°
  halfway;
* rooms (3-5 m wide and deep, walls labelled Wall) behind single doors in recesses along A and
  B, at least two open (their rooms seen through the door, with a desk and a cupboard) and two
  closed;
* boxes and bins against the corridor walls;
* walls across corridor ends and door jambs Other, door leaves Door, clutter Other.

The robot drives A to the junction, up B, once around the hall, back, on along A and down C.
``World.hallways`` lists the four straight corridor pieces (A, B, and C's two), the corridors
present for scoring region finding.
"""

from __future__ import annotations

import itertools

import numpy as np

from romap.labels import Label
from romap.segment_map import LEFT, NO_HALLWAY, NO_SIDE, RIGHT, HallwayFrame
from romap.sim.generate import SPEED, TRAJECTORY_PERIOD, _Transform
from romap.sim.styles import Style
from romap.sim.world import Clutter, Door, SimHallway, Wall, World

#: Gap kept between neighbouring rooms (wall thickness), metres.
ROOM_GAP = 0.2


class _SideFrame:
    """Coordinates along one side of a corridor: ``u`` along it, ``v`` away from the corridor,
    0 on the wall line."""

    def __init__(self, frame: HallwayFrame, side: int) -> None:
        self.axis = np.asarray(frame.axis)
        self.normal = np.asarray(frame.normal) * side
        self.base = np.asarray(frame.origin) + self.normal * frame.width / 2

    def at(self, u: float, v: float = 0.0) -> np.ndarray:
        return self.base + u * self.axis + v * self.normal


class _Plan:
    """Objects of the building in its local frame."""

    def __init__(self, st: Style, rng: np.random.Generator) -> None:
        self.st, self.rng = st, rng
        self.walls: list[Wall] = []
        self.doors: list[Door] = []
        self.clutter: list[Clutter] = []
        self.hallways: list[SimHallway] = []
        self.door_states: list[bool] = []

    def u(self, lo: float, hi: float) -> float:
        return float(self.rng.uniform(lo, hi))

    def wall(self, pts: object, label: Label = Label.WALL, hallway: int = NO_HALLWAY,
             side: int = NO_SIDE) -> None:
        self.walls.append(Wall(f"wall-{len(self.walls)}", np.asarray(pts, float), label,
                               hallway, side))

    def box(self, kind: str, centre: np.ndarray, size: tuple[float, float]) -> None:
        """An axis-aligned clutter box (Other)."""
        (cx, cy), (a, b) = centre, (0.5 * size[0], 0.5 * size[1])
        poly = np.array([[cx - a, cy - b], [cx + a, cy - b], [cx + a, cy + b], [cx - a, cy + b]])
        self.clutter.append(Clutter(f"clutter-{len(self.clutter)}-{kind}", kind, poly))

    def corridor(self, p0: np.ndarray, p1: np.ndarray, width: float) -> int:
        """Register a straight corridor piece from p0 to p1 on its centre line; its index."""
        axis = (p1 - p0) / np.hypot(*(p1 - p0))
        h = len(self.hallways)
        frame = HallwayFrame((float(p0[0]), float(p0[1])), (float(axis[0]), float(axis[1])),
                             width)
        self.hallways.append(SimHallway(h, frame, float(np.hypot(*(p1 - p0)))))
        return h

    def side(self, h: int, side: int, gaps: list[tuple[float, float]], *,
             first_room: float = 0.3) -> None:
        """Wall of corridor ``h`` on ``side`` with openings ``gaps`` (u intervals), and doors
        with rooms behind in the stretches between the openings, from ``first_room`` on."""
        hw = self.hallways[h]
        sf = _SideFrame(hw.frame, side)
        start = 0.0
        for g0, g1 in [*sorted(gaps), (hw.length, hw.length)]:
            u, doors = max(start + 0.3, first_room), []
            while u + 4.0 < g0:
                room_w = min(self.u(3.0, 5.0), g0 - u - 0.3)
                door_w = self.u(*self.st.door_width)
                d0 = u + self.u(0.4, room_w - door_w - 0.4)
                self._door_with_room(h, side, sf, (u, u + room_w), (d0, d0 + door_w))
                doors.append((d0, d0 + door_w))
                u += room_w + ROOM_GAP
            for s, e in [*doors, (g0, g0)]:
                if s - start > 1e-6:
                    self.wall([sf.at(start), sf.at(s)], Label.WALL, h, side)
                    self._wall_clutter(sf, (start, s), 0.5 * hw.frame.width)
                start = e
            start = g1

    def _door_with_room(self, h: int, side: int, sf: _SideFrame, room: tuple[float, float],
                        door: tuple[float, float]) -> None:
        n_open = sum(self.door_states)
        n_closed = len(self.door_states) - n_open
        if min(n_open, n_closed) >= 2:
            is_open = bool(self.rng.random() < 0.6)
        else:
            is_open = n_open <= n_closed
        self.door_states.append(is_open)
        depth = self.u(*self.st.recess_depth)
        angle = (self.u(*self.st.open_angle),) if is_open else (0.0,)
        p0, p1, out = sf.at(door[0]), sf.at(door[1]), sf.normal
        self.doors.append(Door(f"door-{len(self.doors)}", (float(p0[0]), float(p0[1])),
                               (float(p1[0]), float(p1[1])), (float(out[0]), float(out[1])),
                               depth, 1, angle, "start" if self.rng.random() < 0.5 else "end",
                               h, side))
        deep = self.u(3.0, 5.0)
        self.wall([sf.at(room[0], depth), sf.at(room[0], deep), sf.at(room[1], deep),
                   sf.at(room[1], depth)])
        # the room's near wall either side of the recess, seen from inside the room
        self.wall([sf.at(room[0], depth), sf.at(door[0], depth)])
        self.wall([sf.at(door[1], depth), sf.at(room[1], depth)])
        if is_open and room[1] - room[0] > 2.0:  # a desk against the far wall, a cupboard
            along = self.u(0.8, min(1.8, room[1] - room[0] - 0.6))
            c0 = self.u(room[0] + 0.3, room[1] - 0.3 - along)
            self._furniture(sf, (c0, c0 + along), (deep - 0.6, deep - 0.05))
            v0 = self.u(depth + 0.8, deep - 1.4)
            self._furniture(sf, (room[0] + 0.05, room[0] + 0.55), (v0, v0 + 0.6))

    def _wall_clutter(self, sf: _SideFrame, run: tuple[float, float], half: float) -> None:
        """Maybe a box or bin against a wall run, inside the corridor, clear of the path."""
        deep = min(self.u(0.3, 0.5), half - 0.6)
        along = self.u(0.3, 0.6)
        if run[1] - run[0] < along + 0.6 or deep < 0.2 or self.rng.random() > 0.7:
            return
        u0 = self.u(run[0] + 0.3, run[1] - 0.3 - along)
        kind = "box" if self.rng.random() < 0.6 else "bin"
        poly = [sf.at(u0, -0.03), sf.at(u0 + along, -0.03), sf.at(u0 + along, -0.03 - deep),
                sf.at(u0, -0.03 - deep)]
        self.clutter.append(Clutter(f"clutter-{len(self.clutter)}-{kind}", kind,
                                    np.asarray(poly, float)))

    def _furniture(self, sf: _SideFrame, u: tuple[float, float],
                   v: tuple[float, float]) -> None:
        poly = [sf.at(u[0], v[0]), sf.at(u[1], v[0]), sf.at(u[1], v[1]), sf.at(u[0], v[1])]
        self.clutter.append(Clutter(f"clutter-{len(self.clutter)}-furniture", "furniture",
                                    np.asarray(poly, float)))


def _offset(points: np.ndarray, d: float) -> np.ndarray:
    """The polyline ``points`` offset by ``d`` to its left, mitred at the bends."""
    seg = np.diff(points, axis=0)
    n = np.stack([-seg[:, 1], seg[:, 0]], axis=1) / np.hypot(*seg.T)[:, None]
    out = [points[0] + d * n[0]]
    for k in range(1, len(points) - 1):
        m = n[k - 1] + n[k]
        out.append(points[k] + d * m / (m @ n[k]))
    out.append(points[-1] + d * n[-1])
    return np.asarray(out)


def build(st: Style, rng: np.random.Generator) -> tuple[_Plan, np.ndarray]:
    """The building plan and the robot's waypoints (local frame)."""
    pl = _Plan(st, rng)
    wa, la = pl.u(1.8, 2.4), pl.u(45.0, 55.0)
    wb, lb = pl.u(5.0, 6.0), pl.u(14.0, 18.0)
    wc, bend = pl.u(1.6, 2.0), np.deg2rad(pl.u(12.0, 20.0))
    lc1, lc2 = pl.u(6.0, 9.0), pl.u(6.0, 9.0)
    xb = pl.u(0.35, 0.5) * la
    a = pl.corridor(np.array([0.0, 0.0]), np.array([la, 0.0]), wa)
    y0 = wa / 2
    b = pl.corridor(np.array([xb, y0]), np.array([xb, y0 + lb]), wb)
    c_top = np.array([la - wc / 2, -wa / 2])
    c_mid = c_top + lc1 * np.array([0.0, -1.0])
    c_end = c_mid + lc2 * np.array([np.sin(bend), -np.cos(bend)])
    pl.corridor(c_top, c_mid, wc)
    pl.corridor(c_mid, c_end, wc)
    # A: the T junction on its left side, the L junction on its right; end walls across
    pl.side(a, LEFT, [(xb - wb / 2, xb + wb / 2)])
    pl.side(a, RIGHT, [(la - wc, la)])
    pl.wall([[0.0, -wa / 2], [0.0, wa / 2]], Label.OTHER, a)
    pl.wall([[la, wa / 2], [la, -wa / 2]], Label.WALL, a)
    # B: rooms on both sides, open at its top into the hall
    pl.side(b, LEFT, [], first_room=5.5)  # beyond the rooms along A
    pl.side(b, RIGHT, [], first_room=5.5)
    hw, hd = pl.u(12.0, 16.0), pl.u(9.0, 12.0)
    top = y0 + lb
    x0, x1 = xb - hw / 2, xb + hw / 2
    pl.wall([[xb - wb / 2, top], [x0, top], [x0, top + hd], [x1, top + hd], [x1, top],
             [xb + wb / 2, top]])
    # clutter in the hall, outside the robot's loop 2.5 m inside the walls
    for _ in range(int(rng.integers(18, 25))):
        kind = "box" if rng.random() < 0.5 else "furniture"
        size = (pl.u(0.4, 0.7), pl.u(0.4, 0.7)) if kind == "box" else (pl.u(1.0, 2.0),
                                                                         pl.u(0.5, 0.8))
        edge = int(rng.integers(4))
        if edge < 2:
            cx = pl.u(x0 + 1.5, x1 - 1.5)
            if edge == 0 and abs(cx - xb) < 0.5 * wb + 1.5:  # keep the way in from B clear
                cx = xb + np.sign(cx - xb or 1.0) * (0.5 * wb + 1.5)
            cy = top + (pl.u(0.6, 1.4) if edge == 0 else hd - pl.u(0.6, 1.4))
        else:
            cy = pl.u(top + 1.5, top + hd - 1.5)
            cx = x0 + pl.u(0.6, 1.4) if edge == 2 else x1 - pl.u(0.6, 1.4)
            size = size[::-1]  # long side along the wall
        pl.box(kind, np.array([cx, cy]), size)
    pl.box("box", np.array([xb, top + hd / 2]), (pl.u(0.8, 1.5), pl.u(0.8, 1.5)))
    # C: a bent corridor, its walls mitred at the bend
    centre = np.array([c_top, c_mid, c_end])
    for side in (LEFT, RIGHT):
        pl.wall(_offset(centre, side * wc / 2), Label.WALL, 2, side)
    pl.wall([_offset(centre, -wc / 2)[-1], _offset(centre, wc / 2)[-1]], Label.OTHER, 3)
    loop = [[xb, top + 2.5], [x1 - 2.5, top + 2.5], [x1 - 2.5, top + hd - 2.5],
            [x0 + 2.5, top + hd - 2.5], [x0 + 2.5, top + 2.5], [xb, top + 2.5]]
    waypoints = np.array([[1.0, 0.0], [xb, 0.0], *loop, [xb, 0.0], [la - wc / 2, 0.0],
                          c_mid, c_end - 1.0 * (c_end - c_mid) / lc2])
    return pl, waypoints


def trajectory(waypoints: np.ndarray) -> np.ndarray:
    """(T, 4) ``t, x, y, heading`` along the waypoints at the simulator's speed."""
    step = SPEED * TRAJECTORY_PERIOD
    pts, heads = [], []
    for p, q in itertools.pairwise(waypoints):
        d = q - p
        n = max(int(np.ceil(np.hypot(*d) / step)), 1)
        t = np.arange(n)[:, None] / n
        pts.append(p + t * d)
        heads.append(np.full(n, np.arctan2(d[1], d[0])))
    xy = np.concatenate([*pts, waypoints[-1:]])
    heading = np.concatenate([*heads, heads[-1][-1:]])
    t = np.arange(len(xy)) * TRAJECTORY_PERIOD
    return np.column_stack([t, xy, heading])


def generate_building(st: Style, seed: int) -> World:
    """A random building of style ``st`` (see the module docstring), seeded."""
    rng = np.random.default_rng(seed)
    pl, waypoints = build(st, rng)
    traj = trajectory(waypoints)
    angle = float(rng.uniform(-np.pi, np.pi))
    shift = rng.uniform(-20.0, 20.0, size=2)
    tf = _Transform(angle, shift)
    hallways = [SimHallway(h.id, HallwayFrame(tuple(tf.points([h.frame.origin])[0]),
                                              tf.vector(h.frame.axis), h.frame.width),
                           h.length) for h in pl.hallways]
    return World(
        walls=[Wall(w.id, tf.points(w.points), w.label, w.hallway, w.side) for w in pl.walls],
        doors=[tf.door(d) for d in pl.doors],
        clutter=[Clutter(c.id, c.kind, tf.points(c.polygon)) for c in pl.clutter],
        hallways=hallways, trajectory=tf.poses(traj), name=f"{st.name}-{seed}",
        style=st.name, seed=seed,
        parameters={"rotation": angle, "shift_x": float(shift[0]), "shift_y": float(shift[1]),
                    "corridors": float(len(hallways)), "doors": float(len(pl.doors)),
                    "open_doors": float(sum(pl.door_states))},
    )
