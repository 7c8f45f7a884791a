"""Wall-object groups of one labelling unit: which segments aggregate into which Wall object.

The paper has one Wall object per hallway side. Here a unit's segments fall into *groups*, each
with its own Wall object (the line fitted to the group's Wall segments); a Door or Other relates
to the Wall object of its own group, and a segment in no group (or whose group holds no Wall
segment) takes the "no wall" indicator. Groups come from:

* ``SegmentMap.wall_groups`` when the map has them (rooms and halls from ``regions/``: one group
  per wall line), renumbered ``0..G-1`` per unit; ``NO_WALL_GROUP`` stays without a group;
* otherwise the hallway sides (``None`` in the contract means "groups follow sides").

Every group is then cut along its wall direction into runs of at most :data:`MAX_WALL_EXTENT`
metres (equal runs, each segment in the run of its midpoint): *local Wall objects of bounded
extent*. This is part of the model, not an approximation of it: features, the numpy reference,
exact enumeration and the kernel all use the same groups. It bounds what one Wall flip can move
(the group's line and its Doors and Others), so a sweep costs time linear in the unit's size.
The limit was fixed before any evaluation so that no hallway of the four labelled maps (68 m
at most) is cut: the paper's model is unchanged where it was measured.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

#: Longest extent (metres, along its wall direction) of one Wall object's group.
MAX_WALL_EXTENT = 100.0
#: Group index of a segment that belongs to no Wall object.
NO_GROUP = -1
#: Outward normals of the two hallway sides in the instance frame (left is +v).
SIDE_OUTWARD = np.array([[0.0, 1.0], [0.0, -1.0]])


@dataclass(frozen=True)
class WallGroups:
    """Group of every segment and each group's outward normal and members.

    Attributes:
        group: (n,) int64 group index ``0..G-1`` or :data:`NO_GROUP`.
        outward: (G, 2) unit normal pointing away from the unit's centre, per group.
        ptr, members: CSR lists: ``members[ptr[g]:ptr[g + 1]]`` are group ``g``'s segments
            (``members`` holds every segment, those in no group first).
    """

    group: np.ndarray
    outward: np.ndarray
    ptr: np.ndarray
    members: np.ndarray

    @property
    def n_groups(self) -> int:
        return len(self.outward)


def _base_groups(mid: np.ndarray, side: np.ndarray,
                 raw: np.ndarray | None) -> tuple[np.ndarray, np.ndarray]:
    """Groups before cutting: the given ones (renumbered) or the sides, and their normals."""
    if raw is None:
        return side.astype(np.int64), SIDE_OUTWARD.copy()
    raw = np.asarray(raw, dtype=np.int64)
    values = np.unique(raw[raw >= 0])
    base = np.full(len(raw), NO_GROUP, dtype=np.int64)
    outward = np.zeros((len(values), 2))
    for g, v in enumerate(values):
        sel = raw == v
        base[sel] = g
        centre = mid[sel].mean(axis=0)  # the unit's centre is the origin of the instance frame
        norm = math.hypot(*centre)
        outward[g] = centre / norm if norm > 1e-9 else (0.0, 1.0)
    return base, outward


def _cut(a: np.ndarray, b: np.ndarray, sel: np.ndarray, outward: np.ndarray,
         max_extent: float) -> np.ndarray:
    """Run index of the segments ``sel`` of one group (0 when the group is short enough)."""
    along = np.array([-outward[1], outward[0]])
    ua, ub = a[sel] @ along, b[sel] @ along
    lo, hi = float(min(ua.min(), ub.min())), float(max(ua.max(), ub.max()))
    runs = max(1, math.ceil((hi - lo) / max_extent))
    if runs == 1:
        return np.zeros(len(ua), dtype=np.int64)
    width = (hi - lo) / runs
    return np.clip(np.floor((0.5 * (ua + ub) - lo) / width), 0, runs - 1).astype(np.int64)


def wall_groups(a: np.ndarray, b: np.ndarray, side: np.ndarray, raw: np.ndarray | None = None,
                max_extent: float | None = None) -> WallGroups:
    """The Wall-object groups of one unit (see the module docstring).

    Args:
        a, b: (n, 2) segment endpoints in the instance frame (origin at the unit's centre).
        side: (n,) side index 0, 1 or -1 (used when ``raw`` is None).
        raw: (n,) the map's ``wall_groups`` for these segments, or None.
        max_extent: longest run of one group, metres (default :data:`MAX_WALL_EXTENT`).
    """
    max_extent = MAX_WALL_EXTENT if max_extent is None else float(max_extent)
    n = len(a)
    base, base_out = _base_groups(0.5 * (a + b), side, raw)
    group = np.full(n, NO_GROUP, dtype=np.int64)
    outward = []
    for g in range(len(base_out)):
        sel = np.flatnonzero(base == g)
        if len(sel) == 0:
            continue
        run = _cut(a, b, sel, base_out[g], max_extent)
        for r in np.unique(run):  # empty runs get no group
            group[sel[run == r]] = len(outward)
            outward.append(base_out[g])
    order = np.argsort(group, kind="stable")
    ptr = np.searchsorted(group[order], np.arange(len(outward) + 1)).astype(np.int64)
    return WallGroups(group=group, outward=np.array(outward, dtype=float).reshape(-1, 2),
                      ptr=ptr, members=order.astype(np.int64))
