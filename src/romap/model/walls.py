"""Wall objects by physical aggregation: one line per Wall-object group through its Wall segments.

A group is a hallway side (or a room's wall line), cut into runs of bounded extent
(:mod:`romap.model.wall_groups`).

The line is the length-weighted total-least-squares fit to the Wall segments of a side using the
exact integral of each segment's second moments (every point of a segment counts, so a segment
weighs by its length). It is kept as sufficient statistics ``[count, L, ∫x, ∫y, ∫xx, ∫xy, ∫yy]``
summed over the side's Wall segments, so adding or removing a segment is O(1). The line's unit
normal points away from the hallway centre, so signed distances are positive outward. A side
with ``count == 0`` has no Wall object; features then use the "no wall" state (never NaN).

The scalar functions here are written with :mod:`math` only so that the numba kernel compiles
the very same code (identical arithmetic in both samplers).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from romap.labels import Label
from romap.model.instance import HallwayInstance

#: Columns of a side's statistics row.
N_STATS = 7
WALL = int(Label.WALL)


def line_from_moments(  # noqa: PLR0917 - scalar arguments, compiled by numba too
        length: float, sx: float, sy: float, sxx: float, sxy: float, syy: float,
        ox: float, oy: float) -> tuple[float, float, float]:
    """Line ``n·p = c`` (unit normal oriented along ``(ox, oy)``) from summed moments.

    The direction is the major principal axis of the length-weighted scatter matrix (computed
    with square roots only, stable for every angle); an isotropic scatter gives the x axis.
    Requires ``length > 0``.
    """
    cx = sx / length
    cy = sy / length
    cxx = sxx - sx * cx
    cxy = sxy - sx * cy
    cyy = syy - sy * cy
    # major axis (cos t, sin t) from the half-angle of (cos 2t, sin 2t), without trigonometry
    dxx = cxx - cyy
    r = math.sqrt(dxx * dxx + 4.0 * cxy * cxy)
    if r <= 0.0:
        ct, st = 1.0, 0.0
    elif dxx >= 0.0:
        ct = math.sqrt(0.5 * (1.0 + dxx / r))
        st = cxy / (r * ct)
    else:
        st = math.sqrt(0.5 * (1.0 - dxx / r))
        if cxy < 0.0:
            st = -st
        ct = cxy / (r * st)
    nx = -st
    ny = ct
    if nx * ox + ny * oy < 0.0:
        nx = -nx
        ny = -ny
    return nx, ny, nx * cx + ny * cy


def line_from_stats(st: np.ndarray, ox: float, oy: float) -> tuple[float, float, float]:
    """:func:`line_from_moments` of one side's statistics row (call only when ``st[0] > 0``)."""
    return line_from_moments(float(st[1]), float(st[2]), float(st[3]), float(st[4]),
                             float(st[5]), float(st[6]), float(ox), float(oy))


@dataclass
class WallStats:
    """Sufficient statistics of the Wall objects of a unit, shape (G, ``N_STATS``)."""

    stats: np.ndarray

    @classmethod
    def from_labels(cls, inst: HallwayInstance, labels: np.ndarray) -> WallStats:
        """Full recomputation from a labelling."""
        stats = np.zeros((inst.n_groups, N_STATS))
        for g in range(inst.n_groups):
            members = inst.members(g)
            walls = members[labels[members] == WALL]
            stats[g, 0] = len(walls)
            stats[g, 1:] = inst.moments[walls].sum(axis=0)
        return cls(stats)

    def copy(self) -> WallStats:
        return WallStats(self.stats.copy())

    def changed(self, inst: HallwayInstance, k: int, old: int, new: int) -> WallStats:
        """Statistics after segment ``k`` changes label ``old`` -> ``new`` (O(1); self kept)."""
        s = int(inst.group[k])
        if s < 0 or (old == WALL) == (new == WALL):
            return self
        out = self.copy()
        sign = 1.0 if new == WALL else -1.0
        out.stats[s, 0] += sign
        out.stats[s, 1:] += sign * inst.moments[k]
        return out

    def has_wall(self, s: int) -> bool:
        """True when group ``s`` has at least one Wall segment."""
        return bool(self.stats[s, 0] > 0.5)

    def lines(self, inst: HallwayInstance) -> tuple[np.ndarray, np.ndarray]:
        """(G, 3) rows ``[nx, ny, c]`` per group and (G,) bool "group has a Wall object".

        Rows of groups without a Wall object are zero and must not be used as lines.
        """
        n_groups = len(self.stats)
        out = np.zeros((n_groups, 3))
        has = np.array([self.has_wall(g) for g in range(n_groups)], dtype=bool)
        for s in range(n_groups):
            if has[s]:
                out[s] = line_from_stats(self.stats[s], *inst.outward[s])
        return out, has
