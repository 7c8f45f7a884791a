"""Whether a hallway found from the free space is one open band, not a chain of rooms.

A row of rooms joined by doors to each other looks like a corridor to the free-band finder: a
band as wide as the rooms are deep with walls along both sides (the corridor wall and the
building's outer wall). What tells them apart is what lies across the band: a corridor is free
along its length, a chain of rooms is crossed by the walls between the rooms, open only at
their doors. :func:`is_open_band` samples lines along the hallway (the centre line and the
lines at a quarter of the width either side) and asks that on average the longest free stretch
of each cover ``min_open`` of the hallway's length.

A band between furniture and a wall inside a big room has a "wall" on one side over only part
of its length; a corridor has walls along both sides over most of it (``min_wall`` = 0.5: the
doors and openings of a side take less than half of it).

``min_open`` = 0.8 is fixed from what a corridor may hold, not tuned on test maps: a corridor
crossed by nothing keeps all its length; a chain of two or more rooms keeps at most the deepest
room (less than two thirds of a chain of two equal rooms).
"""

from __future__ import annotations

import numpy as np

from romap.grids.occupancy import OccupancyGrid
from romap.hallways.detect import Hallway

#: Share of a hallway's length its lines must run free without a break.
MIN_OPEN = 0.8
#: Share of a hallway's length each side must have a wall along.
MIN_WALL = 0.5
#: Where across a hallway's side line its wall is looked for (m, positive outwards): the side
#: line is the wall's face to within a cell, and a wall one 0.1 m cell thick may lie on either
#: side of it.
WALL_DEPTHS = (-0.15, -0.1, -0.05, 0.0, 0.05, 0.1, 0.2)
#: Offsets of the sampled lines from the centre line, in hallway widths.
LINE_OFFSETS = (-0.25, 0.0, 0.25)


def _longest_true_run(flags: np.ndarray) -> int:
    """Length of the longest run of True in a 1-D bool array."""
    if not flags.any():
        return 0
    padded = np.concatenate([[False], flags, [False]]).astype(np.int8)
    edges = np.flatnonzero(np.diff(padded))
    return int(np.max(edges[1::2] - edges[::2]))


def open_share(hallway: Hallway, free: OccupancyGrid) -> float:
    """Mean over the sampled lines of the longest free stretch's share of the hallway length."""
    f = hallway.frame
    u0, u1 = hallway.extent
    step = 0.5 * free.resolution
    u = np.arange(u0, u1 + 0.5 * step, step)
    if len(u) < 2:
        return 0.0
    origin, axis, normal = np.asarray(f.origin), np.asarray(f.axis), np.asarray(f.normal)
    shares = []
    for offset in LINE_OFFSETS:
        pts = origin + u[:, None] * axis + offset * f.width * normal
        rc = free.cell_of(pts)
        ok = free.inside(rc)
        flags = np.zeros(len(u), dtype=bool)
        flags[ok] = free.free[rc[ok, 0], rc[ok, 1]]
        shares.append(_longest_true_run(flags) / len(u))
    return float(np.mean(shares))


def wall_share(hallway: Hallway, free: OccupancyGrid) -> float:
    """The smaller over the two sides of the share of the hallway's length with a wall (a cell
    that is not free at any of ``WALL_DEPTHS`` across the side line)."""
    f = hallway.frame
    u0, u1 = hallway.extent
    u = np.arange(u0, u1 + 0.25 * free.resolution, 0.5 * free.resolution)
    origin, axis, normal = np.asarray(f.origin), np.asarray(f.axis), np.asarray(f.normal)
    shares = []
    for side in (1.0, -1.0):
        wall = np.zeros(len(u), dtype=bool)
        for depth in WALL_DEPTHS:
            v = side * (0.5 * f.width + depth)
            rc = free.cell_of(origin + u[:, None] * axis + v * normal)
            ok = free.inside(rc)
            blocked = np.ones(len(u), dtype=bool)
            blocked[ok] = ~free.free[rc[ok, 0], rc[ok, 1]]
            wall |= blocked
        shares.append(float(wall.mean()))
    return min(shares)


def is_open_band(hallway: Hallway, free: OccupancyGrid, min_open: float = MIN_OPEN,
                 min_wall: float = MIN_WALL) -> bool:
    """Whether the hallway is a free band without walls across it and with walls along both
    sides over most of its length (module docstring)."""
    return open_share(hallway, free) >= min_open and wall_share(hallway, free) >= min_wall
