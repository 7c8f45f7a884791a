"""Scores of region finding against a simulated world: the corridors found among those present.

A corridor piece of the world (``World.hallways``: a straight stretch with its frame and length)
is *found* when some hallway of the map runs along it: axis within ``max_angle``, centre line
within a quarter of the corridor's width of the true one, and covering at least ``min_cover``
of the corridor's length. A hallway of the map matching no corridor is *spurious*.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from romap.segment_map import SegmentMap
from romap.sim.world import SimHallway


@dataclass(frozen=True)
class CorridorScores:
    """Corridors present and found, and map hallways that match none."""

    present: int
    found: int
    spurious: int


def _covers(frame_hallway: tuple, corridor: SimHallway, max_angle: float,
            min_cover: float) -> bool:
    origin, axis, u0, u1 = frame_hallway
    cf = corridor.frame
    if abs(float(np.dot(axis, cf.axis))) < np.cos(max_angle):
        return False
    ends = origin + np.outer([u0, u1], axis)
    uv = cf.to_frame(ends)
    if np.max(np.abs(uv[:, 1])) > 0.25 * cf.width + 0.25:
        return False
    lo, hi = np.clip(np.sort(uv[:, 0]), 0.0, corridor.length)
    return (hi - lo) >= min_cover * corridor.length


def hallway_extents(seg_map: SegmentMap) -> list[tuple]:
    """Per map hallway: (origin, axis, u_min, u_max) of its segments along its axis."""
    out = []
    for h in seg_map.hallway_ids:
        f = seg_map.frames[h]
        idx = seg_map.hallways == h
        u = np.concatenate([f.to_frame(seg_map.starts[idx])[:, 0],
                            f.to_frame(seg_map.ends[idx])[:, 0]])
        out.append((np.asarray(f.origin), np.asarray(f.axis), float(u.min()), float(u.max())))
    return out


def corridor_scores(seg_map: SegmentMap, corridors: list[SimHallway], *,
                    max_angle: float = float(np.deg2rad(10.0)),
                    min_cover: float = 0.5) -> CorridorScores:
    """How many of the world's corridor pieces the map's hallways found (module docstring)."""
    extents = hallway_extents(seg_map)
    found = sum(any(_covers(e, c, max_angle, min_cover) for e in extents) for c in corridors)
    spurious = sum(not any(_covers(e, c, max_angle, 0.0) for c in corridors) for e in extents)
    return CorridorScores(len(corridors), int(found), int(spurious))
