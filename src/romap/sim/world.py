"""A simulated world: labelled 2-D geometry (walls, doors in recesses, clutter) and a trajectory.

The world is described by objects (what a generator or a user writes), and every object expands
into labelled line *surfaces* (what the laser hits and what extracted segments are scored
against). Labelling conventions follow the paper's hand-labelled maps (see ``docs/simulator.md``):

* hallway side walls are Wall; walls across the hallway axis (end walls, walls of crossing
  corridors, rooms seen through open doors) are Other, as the paper labels them;
* a door's leaf (or both leaves of a closed double door, which the laser sees as one line) is
  Door, whether closed or open;
* the short sides of a door recess (jambs, about as long as the recess is deep) are Other: in the
  paper's maps such pieces are rarely long enough to be extracted, and when they are they are
  labelled Other;
* clutter (boxes, bins, furniture, people) is Other.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from romap.labels import Label
from romap.segment_map import NO_HALLWAY, NO_SIDE, HallwayFrame

#: Kinds of clutter the generator makes; any string is accepted in a world file.
CLUTTER_KINDS = ("box", "bin", "furniture", "person")


@dataclass(frozen=True)
class Wall:
    """A polyline of straight surfaces with one label (Wall for hallway sides)."""

    id: str
    points: np.ndarray  # (K, 2), K >= 2, metres
    label: Label = Label.WALL
    hallway: int = NO_HALLWAY
    side: int = NO_SIDE


@dataclass(frozen=True)
class Door:
    """A door in a recess of a hallway wall.

    ``start`` and ``end`` are the recess mouth on the wall line; the recess goes ``depth`` metres
    along the unit vector ``outward`` (away from the hallway, into the room) to the door frame,
    where the leaves hang. ``leaves`` is 1 (single) or 2 (double: each leaf half the width).
    ``open_deg`` holds per leaf the angle it is swung into the room (0 closed, 90 perpendicular
    to the wall). A single leaf turns about its ``hinge`` ("start" or "end"); double leaves turn
    about the outer frame corners.
    """

    id: str
    start: tuple[float, float]
    end: tuple[float, float]
    outward: tuple[float, float]
    depth: float
    leaves: int = 1
    open_deg: tuple[float, ...] = (0.0,)
    hinge: str = "start"
    hallway: int = NO_HALLWAY
    side: int = NO_SIDE

    @property
    def width(self) -> float:
        """Width of the opening, metres."""
        return float(np.hypot(self.end[0] - self.start[0], self.end[1] - self.start[1]))

    @property
    def is_open(self) -> bool:
        """True when any leaf is swung open."""
        return any(a > 0 for a in self.open_deg)


@dataclass(frozen=True)
class Clutter:
    """A small closed polygon (box, bin, furniture, person) labelled Other."""

    id: str
    kind: str
    polygon: np.ndarray  # (K, 2), K >= 3, closed implicitly
    label: Label = Label.OTHER


@dataclass(frozen=True)
class SimHallway:
    """A hallway of the world: its true frame (centre line, axis, width) and its length."""

    id: int
    frame: HallwayFrame
    length: float


@dataclass(frozen=True)
class Surfaces:
    """M labelled line surfaces: the flat form of a world, used for ray casting and truth.

    ``owners`` are the ids of the objects the surfaces come from and ``parts`` name the piece
    ("wall", "leaves", "leaf-0", "jamb-start", "edge-2", ...); ``ids`` are ``owner/part``.
    """

    starts: np.ndarray
    ends: np.ndarray
    labels: np.ndarray
    ids: list[str]
    owners: list[str]
    parts: list[str]
    hallways: np.ndarray
    sides: np.ndarray

    def __len__(self) -> int:
        return len(self.starts)

    @property
    def lengths(self) -> np.ndarray:
        """(M,) surface lengths in metres."""
        return np.hypot(*(self.ends - self.starts).T)


@dataclass
class World:
    """Everything a simulation needs: geometry objects, hallways and the robot's trajectory.

    ``trajectory`` is (T, 4) rows ``t, x, y, theta`` (seconds, metres, radians) of the true
    robot (and laser) pose. ``parameters`` records the generator's draws for reproducibility.
    """

    walls: list[Wall] = field(default_factory=list)
    doors: list[Door] = field(default_factory=list)
    clutter: list[Clutter] = field(default_factory=list)
    hallways: list[SimHallway] = field(default_factory=list)
    trajectory: np.ndarray = field(default_factory=lambda: np.zeros((0, 4)))
    name: str = ""
    style: str = ""
    seed: int | None = None
    parameters: dict[str, float] = field(default_factory=dict)

    def surfaces(self) -> Surfaces:
        """Expand every object into labelled line surfaces (zero-length pieces dropped)."""
        rows: list[tuple[np.ndarray, np.ndarray, int, str, str, int, int]] = []
        for wall in self.walls:
            pts = np.asarray(wall.points, float)
            many = len(pts) > 2
            for k in range(len(pts) - 1):
                part = f"wall-{k}" if many else "wall"
                rows.append((pts[k], pts[k + 1], int(wall.label), wall.id, part,
                             wall.hallway, wall.side))
        for door in self.doors:
            for a, b, label, part in door_surfaces(door):
                rows.append((a, b, label, door.id, part, door.hallway, door.side))
        for item in self.clutter:
            poly = np.asarray(item.polygon, float)
            for k in range(len(poly)):
                rows.append((poly[k], poly[(k + 1) % len(poly)], int(item.label), item.id,
                             f"edge-{k}", NO_HALLWAY, NO_SIDE))
        rows = [r for r in rows if np.hypot(*(r[1] - r[0])) > 1e-9]
        return Surfaces(
            starts=np.array([r[0] for r in rows], float).reshape(-1, 2),
            ends=np.array([r[1] for r in rows], float).reshape(-1, 2),
            labels=np.array([r[2] for r in rows], np.int8),
            ids=[f"{r[3]}/{r[4]}" for r in rows],
            owners=[r[3] for r in rows],
            parts=[r[4] for r in rows],
            hallways=np.array([r[5] for r in rows], np.int64),
            sides=np.array([r[6] for r in rows], np.int8),
        )


def door_surfaces(door: Door) -> list[tuple[np.ndarray, np.ndarray, int, str]]:
    """The surfaces of a door: jambs (Other) and leaves (Door), as ``(start, end, label, part)``.

    Closed leaves that touch are one surface ("leaves"): the laser cannot see the seam.
    """
    p0, p1 = np.asarray(door.start, float), np.asarray(door.end, float)
    n = np.asarray(door.outward, float)
    n = n / np.hypot(*n)
    width = float(np.hypot(*(p1 - p0)))
    u = (p1 - p0) / width
    b0, b1 = p0 + door.depth * n, p1 + door.depth * n
    out: list[tuple[np.ndarray, np.ndarray, int, str]] = []
    if door.depth > 0:
        out.append((p0, b0, int(Label.OTHER), "jamb-start"))
        out.append((p1, b1, int(Label.OTHER), "jamb-end"))
    door_label = int(Label.DOOR)
    if door.leaves == 1:
        angle = np.deg2rad(door.open_deg[0])
        if angle == 0:
            out.append((b0, b1, door_label, "leaves"))
        elif door.hinge == "start":
            out.append((b0, b0 + width * (np.cos(angle) * u + np.sin(angle) * n), door_label,
                        "leaf-0"))
        else:
            out.append((b1, b1 + width * (-np.cos(angle) * u + np.sin(angle) * n), door_label,
                        "leaf-0"))
        return out
    half = 0.5 * width
    a0, a1 = (np.deg2rad(a) for a in door.open_deg[:2])
    if a0 == 0 and a1 == 0:
        out.append((b0, b1, door_label, "leaves"))
        return out
    out.append((b0, b0 + half * (np.cos(a0) * u + np.sin(a0) * n), door_label, "leaf-0"))
    out.append((b1, b1 + half * (-np.cos(a1) * u + np.sin(a1) * n), door_label, "leaf-1"))
    return out
