"""Corridor candidates from the free space alone: long straight bands of free cells.

For each of the map's two dominant directions (the length-squared-weighted wall direction of
the segments and its perpendicular) the free mask is resampled on a lattice aligned with the
direction. A free cell is a *band cell* when the free run across it (perpendicular to the
direction) is ``hallways.min_width`` to ``hallways.max_width`` wide and the free run along it is
at least ``BAND_ASPECT`` times that width and ``trajectory.min_run_length`` long. Each connected
group of band cells gives a centre line (the middle of the band in every lattice column), which
is cut into straight pieces like a robot path; every piece is a candidate run. This is what
finds hallways in grids without a path and corridors the robot only looked into.
"""

from __future__ import annotations

import numpy as np
from scipy import ndimage

from romap.grids.occupancy import OccupancyGrid
from romap.hallways.frames import dominant_direction
from romap.hallways.trajectory import StraightRun, make_run, straight_pieces
from romap.regions.params import RegionParams
from romap.segment_map import SegmentMap

#: A band is at least this many times as long as it is wide.
BAND_ASPECT = 3.0
#: Spacing of the aligned lattice (m): fine enough for corridors of 1 m and more.
BAND_STEP = 0.2


def _forward_counts(m: np.ndarray) -> np.ndarray:
    """Per cell, how many True cells end at it along the last axis (0 where False)."""
    c = np.cumsum(m, axis=-1)
    return c - np.maximum.accumulate(np.where(m, 0, c), axis=-1)


def run_lengths(mask: np.ndarray, axis: int) -> np.ndarray:
    """Per cell, the length (cells) of the run of True along ``axis`` it lies in (0 if False)."""
    m = np.moveaxis(np.asarray(mask, dtype=bool), axis, -1)
    forward = _forward_counts(m)
    backward = _forward_counts(m[..., ::-1])[..., ::-1]
    out = np.where(m, forward + backward - 1, 0)
    return np.moveaxis(out, -1, axis)


def _lattice(free: OccupancyGrid, axis: np.ndarray,
             res: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Free mask sampled every ``res`` m on a lattice aligned with ``axis``:
    (mask[v, u], u values, v values)."""
    h, w = free.shape
    corners = free.centre_of(np.array([[0, 0], [0, w - 1], [h - 1, 0], [h - 1, w - 1]]))
    normal = np.array([-axis[1], axis[0]])
    u = corners @ axis
    v = corners @ normal
    us = np.arange(u.min(), u.max() + res, res)
    vs = np.arange(v.min(), v.max() + res, res)
    pts = us[None, :, None] * axis + vs[:, None, None] * normal
    cells = free.cell_of(pts)
    inside = free.inside(cells)
    mask = np.zeros(inside.shape, dtype=bool)
    rc = cells[inside]
    mask[inside] = free.free[rc[:, 0], rc[:, 1]]
    return mask, us, vs


def _bands_along(free: OccupancyGrid, axis: np.ndarray, p: RegionParams) -> list[StraightRun]:
    res = max(free.resolution, BAND_STEP)
    mask, us, vs = _lattice(free, axis, res)
    across = run_lengths(mask, axis=0) * res
    along = run_lengths(mask, axis=1) * res
    need = np.maximum(BAND_ASPECT * across, p.trajectory.min_run_length)
    band = (mask & (across >= p.hallways.min_width) & (across <= p.hallways.max_width)
            & (along >= need))
    labels, _ = ndimage.label(band, structure=np.ones((3, 3)))
    normal = np.array([-axis[1], axis[0]])
    runs = []
    for k, sl in enumerate(ndimage.find_objects(labels), start=1):
        if sl is None:
            continue
        part = labels[sl] == k
        cols = np.flatnonzero(part.any(axis=0))
        if len(cols) * res < p.trajectory.min_run_length:
            continue
        v_idx = np.arange(sl[0].start, sl[0].stop)
        counts = part[:, cols].sum(axis=0)
        v_mid = (part[:, cols] * v_idx[:, None]).sum(axis=0) / counts
        u_vals = us[sl[1].start + cols]
        v_vals = np.interp(v_mid, np.arange(len(vs)), vs)
        centre = u_vals[:, None] * axis + v_vals[:, None] * normal
        runs += [make_run(piece) for piece in straight_pieces(centre, p.trajectory)]
    return [r for r in runs if r.length >= p.trajectory.min_run_length]


def band_runs(free: OccupancyGrid, seg_map: SegmentMap, p: RegionParams) -> list[StraightRun]:
    """Candidate runs along the free bands of the grid, in both dominant directions."""
    if len(seg_map) == 0 or not free.free.any():
        return []
    axis = dominant_direction(seg_map.starts, seg_map.ends)
    runs = []
    for direction in (axis, np.array([-axis[1], axis[0]])):
        runs += _bands_along(free, direction, p)
    return runs
