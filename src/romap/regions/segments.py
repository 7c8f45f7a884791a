"""Segments into regions, and the dominant wall lines of rooms and halls.

A segment inside a hallway's box belongs to that hallway (:func:`romap.hallways.assign_hallways`:
at a junction, to the hallway it is most parallel to). Every other segment belongs to the region
of the free cells nearest to three points along it (a quarter, half and three quarters of its
length), by majority, when they lie within ``segment_reach``; otherwise to no region (counted).

A room's wall lines are found per dominant direction (the region's wall direction and its
perpendicular): the offsets of the segments parallel to it are split where they leave a gap of
more than ``wall_gap``, and the two clusters holding most length (at least ``min_wall_length``)
are wall lines (``wall_lines_per_direction``; ``extra_wall_directions`` adds the directions of
long segments off both). A segment's wall group is the nearest parallel wall line within
``wall_offset``.
"""

from __future__ import annotations

import numpy as np
from scipy import ndimage

from romap.grids.occupancy import OccupancyGrid
from romap.hallways.frames import dominant_direction
from romap.regions.params import RegionParams
from romap.segment_map import NO_REGION, NO_WALL_GROUP, SegmentMap

Line = tuple[tuple[float, float], tuple[float, float]]
_FRACTIONS = (0.25, 0.5, 0.75)
#: A hallway segment this far (m) beyond its wall line may be a room's (a wall is thicker).
BEHIND = 0.1


class NearestRegion:
    """Region of the labelled cell nearest to a point, within a reach (one distance transform
    for all queries)."""

    def __init__(self, free: OccupancyGrid, cells: np.ndarray, reach: float) -> None:
        self.free, self.cells, self.reach = free, cells, reach
        labelled = cells != NO_REGION
        self.empty = not labelled.any()
        if not self.empty:
            self.dist, self.index = ndimage.distance_transform_edt(~labelled,
                                                                   return_indices=True)

    def __call__(self, points: np.ndarray) -> np.ndarray:
        """(P,) region of the nearest labelled cell within ``reach`` m of each point, else -1."""
        out = np.full(len(points), NO_REGION, dtype=np.int64)
        if self.empty or len(points) == 0:
            return out
        rc = self.free.cell_of(points)
        ok = self.free.inside(rc)
        r, c = rc[ok, 0], rc[ok, 1]
        near = self.dist[r, c] * self.free.resolution <= self.reach
        found = self.cells[self.index[0][r, c], self.index[1][r, c]]
        out[np.flatnonzero(ok)] = np.where(near, found, NO_REGION)
        return out


def segment_regions(seg_map: SegmentMap, free: OccupancyGrid, cells: np.ndarray,
                    n_hallways: int, p: RegionParams) -> np.ndarray:
    """(N,) region of each segment: the majority region of the free cells nearest to it; a
    segment in a hallway's box stays in its hallway unless those cells are a room's and it
    lies behind the hallway's wall line (a room wall behind a thin corridor wall)."""
    n = len(seg_map)
    if n == 0:
        return np.zeros(0, dtype=np.int64)
    a, b = seg_map.starts, seg_map.ends
    nearest = NearestRegion(free, cells, p.segment_reach)
    votes = np.stack([nearest(a + t * (b - a)) for t in _FRACTIONS], axis=1)
    voted = np.full(n, NO_REGION, dtype=np.int64)
    for k, row in enumerate(votes):
        values, counts = np.unique(row[row != NO_REGION], return_counts=True)
        if len(values):
            top = values[counts == counts.max()]
            voted[k] = votes[k, 1] if votes[k, 1] in top else int(top[0])
    hall = seg_map.hallways.astype(np.int64)
    leave = (hall != NO_REGION) & (voted >= n_hallways) & _behind_wall(seg_map)
    return np.where((hall != NO_REGION) & ~leave, hall, voted)


def _behind_wall(seg_map: SegmentMap) -> np.ndarray:
    """(N,) True for hallway segments whose midpoint lies beyond their hallway's wall line
    (by more than ``BEHIND``): only those may belong to the room behind."""
    out = np.zeros(len(seg_map), dtype=bool)
    for h, frame in seg_map.frames.items():
        idx = np.flatnonzero(seg_map.hallways == h)
        v = frame.to_frame(seg_map.midpoints[idx])[:, 1]
        out[idx] = np.abs(v) > 0.5 * frame.width + BEHIND
    return out


def _clusters(offsets: np.ndarray, weights: np.ndarray, gap: float) -> list[np.ndarray]:
    """Index groups of sorted 1-D offsets split where consecutive ones are > ``gap`` apart."""
    order = np.argsort(offsets)
    cuts = np.flatnonzero(np.diff(offsets[order]) > gap) + 1
    return [g for g in np.split(order, cuts) if weights[g].sum() > 0]


def _line_directions(dirs: np.ndarray, lengths: np.ndarray, axis: np.ndarray,
                     p: RegionParams) -> list[np.ndarray]:
    """Directions to look for wall lines along: the room's axis and its perpendicular, then
    (``p.extra_wall_directions``) the direction of each segment of at least
    ``min_wall_length`` more than a third of ``wall_angle`` off every one already taken,
    longest first (a bent or slanted wall)."""
    out = [axis, np.array([-axis[1], axis[0]])]
    if not p.extra_wall_directions:
        return out
    cos = np.cos(p.wall_angle / 3.0)
    for k in np.argsort(-lengths):
        if lengths[k] < p.min_wall_length:
            break
        if all(abs(float(dirs[k] @ d)) < cos for d in out):
            out.append(dirs[k] / max(float(np.hypot(*dirs[k])), 1e-12))
    return out


def room_wall_lines(seg_map: SegmentMap, index: np.ndarray,
                    p: RegionParams) -> tuple[list[Line], np.ndarray]:
    """Wall lines of the room holding segments ``index``, and each one's group (or -1).

    Per direction (:func:`_line_directions`; a segment counts for the one nearest its own),
    the ``p.wall_lines_per_direction`` clusters holding most length (None: every cluster) of at
    least ``min_wall_length`` are lines."""
    groups = np.full(len(index), NO_WALL_GROUP, dtype=np.int64)
    lines: list[Line] = []
    if len(index) == 0:
        return lines, groups
    starts, ends = seg_map.starts[index], seg_map.ends[index]
    lengths = seg_map.lengths[index]
    mids = 0.5 * (starts + ends)
    dirs = seg_map.directions[index]
    axis = dominant_direction(starts, ends)
    best_dist = np.full(len(index), np.inf)
    directions = _line_directions(dirs, lengths, axis, p)
    closest = np.argmax(np.abs(dirs @ np.array(directions).T), axis=1)
    for k, direction in enumerate(directions):
        normal = np.array([-direction[1], direction[0]])
        parallel = (np.abs(dirs @ direction) >= np.cos(p.wall_angle)) & (closest == k)
        idx = np.flatnonzero(parallel)
        if len(idx) == 0:
            continue
        offsets = mids[idx] @ normal
        clusters = _clusters(offsets, lengths[idx], p.wall_gap)
        clusters.sort(key=lambda g: -lengths[idx[g]].sum())
        for g in clusters[:p.wall_lines_per_direction]:
            members = idx[g]
            if lengths[members].sum() < p.min_wall_length:
                continue
            c = float(np.average(offsets[g], weights=lengths[members]))
            u = np.concatenate([starts[members] @ direction, ends[members] @ direction])
            p0 = u.min() * direction + c * normal
            p1 = u.max() * direction + c * normal
            line_id = len(lines)
            lines.append(((float(p0[0]), float(p0[1])), (float(p1[0]), float(p1[1]))))
            dist = np.abs(mids[idx] @ normal - c)
            take = (dist <= p.wall_offset) & (dist < best_dist[idx])
            groups[idx[take]] = line_id
            best_dist[idx[take]] = dist[take]
    return lines, groups
