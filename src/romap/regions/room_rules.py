"""What the geometry of a room or hall rules out, applied to the model's labelling of it.

In a hallway the model's Wall objects are the two sides. In a room or hall, Wall means "on one
of the region's wall lines" (:func:`romap.regions.segments.room_wall_lines`), and a door stands
in the region's boundary, never in the middle of its free space. So:

* a segment in no wall group (``NO_WALL_GROUP``) cannot be Wall;
* in a room (not a hall: rows of furniture there make wall lines of their own), a segment
  at least ``long_wall`` (2 m) long whose midpoint lies within ``on_line`` (0.25 m) of its
  wall group's line is Wall: in the paper's four
  hand-labelled maps 97 of the 101 segments of 2 m or more are Walls, and a room model
  trained on the short glimpses of simulated rooms would call real rooms' long walls Other;
* a *free-standing* segment (its midpoint inside the region's outline and farther than
  ``margin`` from it: furniture and clutter standing in the room, seen from the free space
  around it) cannot be Wall or Door: it is Other (whatever its length).

The model cannot clamp a label, so the rules condition each segment's marginal, not the joint
labelling: the excluded labels' marginals are set to 0 and the rest renormalised (evenly when
nothing is left), and a segment whose label is excluded takes the most probable allowed one.
Which rules run and ``margin`` were chosen on simulated buildings of seeds 100-107, never on
the benchmark's seeds 0-2 (``benchmarks/room_model_choice.py``, ``docs/extraction.md``).
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from romap.labels import Label
from romap.segment_map import NO_WALL_GROUP, Region, SegmentMap

#: A segment whose midpoint lies this far (m) inside its region's outline stands free.
FREE_STANDING_MARGIN = 0.5
#: A segment at least this long (m) on its wall line is Wall (module docstring).
LONG_WALL = 2.0
#: ... when its midpoint is this close (m) to the line (``RegionParams.wall_gap``).
ON_LINE = 0.25


def distance_to_outline(points: np.ndarray, outline: np.ndarray) -> np.ndarray:
    """(P,) distance (m) from each point to the closed polygon ``outline`` (K, 2)'s boundary."""
    a = np.asarray(outline, dtype=float)
    b = np.roll(a, -1, axis=0)
    d = b - a
    length2 = np.maximum(np.einsum("ij,ij->i", d, d), 1e-18)
    rel = points[:, None, :] - a[None, :, :]
    t = np.clip(np.einsum("pkj,kj->pk", rel, d) / length2, 0.0, 1.0)
    nearest = a[None] + t[..., None] * d[None]
    return np.min(np.linalg.norm(points[:, None, :] - nearest, axis=2), axis=1)


def free_standing(view: SegmentMap, outline: np.ndarray, margin: float) -> np.ndarray:
    """(N,) True for segments whose midpoint lies inside ``outline`` and more than ``margin``
    from its boundary (all False for an outline of fewer than three corners)."""
    outline = np.asarray(outline, dtype=float).reshape(-1, 2)
    if len(outline) < 3 or len(view) == 0:
        return np.zeros(len(view), dtype=bool)
    from matplotlib.path import Path as PolygonPath  # noqa: PLC0415  (labelling never draws)

    mids = view.midpoints
    inside = PolygonPath(outline).contains_points(mids)
    return inside & (distance_to_outline(mids, outline) > margin)


def line_distance(view: SegmentMap, region: Region) -> np.ndarray:
    """(N,) distance (m) from each segment's midpoint to the infinite line of its wall group
    (``region.wall_lines``); inf for a segment in no group."""
    out = np.full(len(view), np.inf)
    groups = view.wall_groups
    if groups is None or not region.wall_lines:
        return out
    lines = np.asarray(region.wall_lines, dtype=float).reshape(-1, 2, 2)
    ok = np.flatnonzero((groups >= 0) & (groups < len(lines)))
    a, b = lines[groups[ok], 0], lines[groups[ok], 1]
    d = b - a
    norm = np.maximum(np.hypot(d[:, 0], d[:, 1]), 1e-12)
    rel = view.midpoints[ok] - a
    out[ok] = np.abs(d[:, 0] * rel[:, 1] - d[:, 1] * rel[:, 0]) / norm
    return out


def _exclude(labels: np.ndarray, marginals: np.ndarray | None, rows: np.ndarray,
             banned: list[int]) -> None:
    """Condition rows ``rows`` on not being any of ``banned`` (in place)."""
    if not rows.any():
        return
    allowed = [lab for lab in Label if lab not in banned]
    if marginals is None:
        bad = rows & np.isin(labels, banned)
        labels[bad] = Label.OTHER if Label.OTHER in allowed else allowed[0]
        return
    rest = marginals[rows].copy()
    rest[:, banned] = 0.0
    total = rest.sum(axis=1, keepdims=True)
    even = np.zeros(len(Label))
    even[allowed] = 1.0 / len(allowed)
    rest = np.where(total > 0, rest / np.where(total > 0, total, 1.0), even)
    marginals[rows] = rest
    # ties go to the last allowed label (Other before Door): furniture is the commoner case
    best = np.asarray(allowed)[len(allowed) - 1 - np.argmax(rest[:, allowed[::-1]], axis=1)]
    idx = np.flatnonzero(rows)
    change = np.isin(labels[idx], banned)
    labels[idx[change]] = best[change]


def apply_room_rules(view: SegmentMap, region: Region, labelled: SegmentMap, *,
                     margin: float | None = FREE_STANDING_MARGIN,
                     long_wall: float | None = LONG_WALL,
                     on_line: float = ON_LINE) -> SegmentMap:
    """``labelled`` (the model's labelling of room or hall unit ``view``) with the labels the
    region's geometry rules out removed (module docstring); ``margin`` None: no free-standing
    rule; ``long_wall`` None: no long-wall rule. Hallway units are returned as they are."""
    if region.kind == "hallway" or len(view) == 0:
        return labelled
    labels = labelled.labels.copy()
    marginals = None if labelled.marginals is None else labelled.marginals.copy()
    if view.wall_groups is not None:
        _exclude(labels, marginals, view.wall_groups == NO_WALL_GROUP, [Label.WALL])
        if long_wall is not None and region.kind == "room":
            long = (view.lengths >= long_wall) & (line_distance(view, region) <= on_line)
            _exclude(labels, marginals, long, [Label.DOOR, Label.OTHER])
    if margin is not None:
        _exclude(labels, marginals, free_standing(view, region.outline, margin),
                 [Label.WALL, Label.DOOR])
    return replace(labelled, labels=labels.astype(labelled.labels.dtype), marginals=marginals)
