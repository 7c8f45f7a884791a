"""Labelling units: the view of a map the model labels for one region.

The model labels one *unit* at a time, the segments of one ``hallways`` index (see
:class:`~romap.segment_map.SegmentMap`). A hallway region's unit is the hallway as it is. A room
or hall becomes a unit whose ``wall_groups`` are its wall lines (one Wall object per dominant
wall line, the shared contract).

The model honours ``wall_groups`` (:data:`MODEL_HONOURS_WALL_GROUPS` is on: on simulated
buildings, seeds 0-2, rooms and halls went from 41.7/42.9/44.2% to 45.2/48.1/48.8% correct,
hallways unchanged). With it off, a room is labelled through the per-side model instead: its
frame's axis runs along its first (longest) wall line, the centre line midway between that line
and the parallel wall line across the room (the two sides' Wall objects stand in for those two
wall lines). The segments of these two wall groups get the side their midpoint lies on; every
other segment (wall lines across the axis, furniture standing in the room) gets no side: no Wall
object, local and neighbourhood features only.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from romap.hallways.frames import NOMINAL_HALLWAY_WIDTH
from romap.segment_map import (
    LEFT,
    NO_SIDE,
    NO_WALL_GROUP,
    RIGHT,
    HallwayFrame,
    Region,
    SegmentMap,
)

#: True: rooms and halls aggregate one Wall object per wall line (``wall_groups``); False: the
#: per-side stand-in of the module docstring.
MODEL_HONOURS_WALL_GROUPS = True
#: Wall lines within this angle of the room's axis are parallel to it (rad).
_PARALLEL = np.deg2rad(15.0)


def unit_view(seg_map: SegmentMap, region: Region) -> tuple[np.ndarray, SegmentMap]:
    """Positions of the region's segments in ``seg_map`` and the map the model labels."""
    idx = np.flatnonzero(seg_map.regions == region.id)
    if region.kind == "hallway":
        return idx, seg_map.subset(idx)
    view = seg_map.subset(idx)
    groups = (view.wall_groups if view.wall_groups is not None
              else np.full(len(idx), NO_WALL_GROUP, dtype=np.int64))
    zeros = np.zeros(len(idx), dtype=np.int64)
    if MODEL_HONOURS_WALL_GROUPS:
        return idx, replace(view, hallways=zeros, sides=np.full(len(idx), NO_SIDE),
                            wall_groups=groups, frames={})
    frame, pair = room_frame(view, region)
    v = frame.to_frame(view.midpoints)[:, 1]
    sides = np.where(v >= 0.0, LEFT, RIGHT).astype(np.int8)
    sides[~np.isin(groups, pair)] = NO_SIDE
    return idx, replace(view, hallways=zeros, sides=sides, wall_groups=None,
                        frames={0: frame})


def room_frame(view: SegmentMap, region: Region) -> tuple[HallwayFrame, np.ndarray]:
    """The per-side frame of a room (module docstring) and the wall lines it stands for."""
    lines = np.asarray(region.wall_lines, dtype=float).reshape(-1, 2, 2)
    centre = (np.asarray(region.outline, dtype=float).mean(axis=0) if len(region.outline)
              else view.midpoints.mean(axis=0) if len(view) else np.zeros(2))
    if len(lines) == 0:
        return HallwayFrame(tuple(map(float, centre)), (1.0, 0.0), NOMINAL_HALLWAY_WIDTH), \
            np.zeros(0, dtype=np.int64)
    d = lines[:, 1] - lines[:, 0]
    d = d / np.maximum(np.hypot(d[:, 0], d[:, 1]), 1e-12)[:, None]
    axis = d[0]
    normal = np.array([-axis[1], axis[0]])
    parallel = np.abs(d @ axis) >= np.cos(_PARALLEL)
    offsets = lines.mean(axis=1) @ normal
    mine = offsets[0]
    others = offsets[parallel & (np.abs(offsets - mine) > 0.5)]
    pair = [0]
    if len(others):
        k = int(np.argmax(np.where(parallel & (np.abs(offsets - mine) > 0.5),
                                   np.abs(offsets - mine), -1.0)))
        pair.append(k)
        mid, width = 0.5 * (mine + offsets[k]), float(abs(offsets[k] - mine))
    else:
        side = np.sign((centre @ normal) - mine) or 1.0
        mid, width = mine + side * 0.5 * NOMINAL_HALLWAY_WIDTH, NOMINAL_HALLWAY_WIDTH
    along = centre @ axis
    origin = along * axis + mid * normal
    frame = HallwayFrame((float(origin[0]), float(origin[1])), (float(axis[0]), float(axis[1])),
                         width)
    return frame, np.asarray(pair, dtype=np.int64)
