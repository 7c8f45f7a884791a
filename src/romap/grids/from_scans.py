"""A log's laser scans ray-cast into an :class:`~romap.grids.occupancy.OccupancyGrid`.

Every beam with a return marks the cells it passes through as *seen free* and the cell of its
end point as *hit*. The cells a beam passes are those holding the points ``p0 + t (p1 - p0)`` for
``t = k / n``, ``k = 0 .. n - 1``, with ``n = ceil(|p1 - p0| / (0.5 resolution))``: half-cell
steps, so no cell a beam crosses is skipped by more than a corner. A cell is OCCUPIED when at
least ``min_hits`` beams ended in it and hits are at least ``hit_share`` of the beams that saw it
(people walking through a corridor leave few hits against many passes), FREE when some beam
passed it, UNKNOWN otherwise. Beams without a return (NaN) carry no information and are skipped.

The counting runs in one numba kernel over all beams; :func:`count_rays_numpy` is the plain-numpy
reference the tests compare it with, cell for cell.
"""

from __future__ import annotations

from dataclasses import dataclass

import numba
import numpy as np

from romap import numba_cache
from romap.errors import InputError
from romap.grids.occupancy import FREE, OCCUPIED, UNKNOWN, OccupancyGrid
from romap.scan_log import ScanLog

numba_cache.configure()  # before any cache=True kernel is defined


@dataclass(frozen=True)
class RasterParams:
    """Parameters of ray-casting scans into a grid (metres, counts, fractions).

    Attributes:
        resolution: cell size (m). Default 0.1.
        max_range: returns farther than this are cut to free space up to this range, without a
            hit (m). Default 15, as line extraction's ``max_range``.
        min_hits: fewest beam end points for an occupied cell. Default 1.
        hit_share: ... and hits / (hits + passes) at least this. Default 0.2.
        margin: free border around the data's bounding box (m). Default 1.
        max_cells: larger grids are refused with a clear error (bounded memory). Default 40e6.
        scan_step, scan_turn: a scan is cast only when the laser moved at least ``scan_step``
            (m) or turned at least ``scan_turn`` (rad) since the last cast scan; a robot
            standing still adds no information, only time. Defaults 0.25 m and 10 degrees.
    """

    resolution: float = 0.1
    max_range: float = 15.0
    min_hits: int = 1
    hit_share: float = 0.2
    margin: float = 1.0
    max_cells: int = 40_000_000
    scan_step: float = 0.25
    scan_turn: float = float(np.deg2rad(10.0))


def moving_scans(poses: np.ndarray, step: float, turn: float) -> np.ndarray:
    """Indices of the scans taken after the laser moved ``step`` or turned ``turn`` since the
    previous kept scan (the first scan is always kept)."""
    keep = []
    last = None
    for k, (x, y, th) in enumerate(poses):
        if not np.all(np.isfinite((x, y, th))):
            continue
        if last is None or (np.hypot(x - last[0], y - last[1]) >= step
                            or abs(np.angle(np.exp(1j * (th - last[2])))) >= turn):
            keep.append(k)
            last = (x, y, th)
    return np.asarray(keep, dtype=np.int64)


def beams_of(log: ScanLog, max_range: float,
             scans: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(R, 2) beam origins, (R, 2) end points cut to ``max_range``, (R,) bool: ends in a hit;
    of the scans ``scans`` (default all)."""
    ok = np.isfinite(log.beam_ranges) & np.isfinite(log.beam_angles) & (log.beam_ranges > 0)
    scan = log.beam_scans()
    if scans is not None:
        chosen = np.zeros(len(log), dtype=bool)
        chosen[scans] = True
        ok &= chosen[scan]
    beam = np.flatnonzero(ok)
    scan = scan[beam]
    r = log.beam_ranges[beam]
    hit = r <= max_range
    r = np.minimum(r, max_range)
    pose = log.laser_poses[scan]
    th = pose[:, 2] + log.beam_angles[beam]
    origins = pose[:, :2]
    ends = origins + r[:, None] * np.stack([np.cos(th), np.sin(th)], axis=1)
    return origins, ends, hit


@numba.njit(cache=True)
def _count_rays(  # noqa: PLR0917 - numba kernels take positional arrays
        origins: np.ndarray, ends: np.ndarray, hit: np.ndarray, ox: float, oy: float,
        res: float, passes: np.ndarray, hits: np.ndarray) -> None:  # pragma: no cover
    h, w = passes.shape
    step = 0.5 * res
    for k in range(len(origins)):
        x0, y0 = origins[k, 0], origins[k, 1]
        dx, dy = ends[k, 0] - x0, ends[k, 1] - y0
        n = int(np.ceil(np.sqrt(dx * dx + dy * dy) / step))
        last_r, last_c = -1, -1
        for i in range(n):
            t = i / n
            c = int(np.floor((x0 + t * dx - ox) / res))
            r = int(np.floor((y0 + t * dy - oy) / res))
            if (r != last_r or c != last_c) and 0 <= r < h and 0 <= c < w:
                passes[r, c] += 1
            last_r, last_c = r, c
        if hit[k]:
            c = int(np.floor((ends[k, 0] - ox) / res))
            r = int(np.floor((ends[k, 1] - oy) / res))
            if 0 <= r < h and 0 <= c < w:
                hits[r, c] += 1


def count_rays_numpy(origins: np.ndarray, ends: np.ndarray, hit: np.ndarray, *,
                     origin: tuple[float, float], res: float,
                     shape: tuple[int, int]) -> tuple[np.ndarray, np.ndarray]:
    """Plain-numpy reference of the kernel: (passes, hits) per cell, same sampling."""
    passes = np.zeros(shape, dtype=np.int32)
    hits = np.zeros(shape, dtype=np.int32)
    h, w = shape
    for k in range(len(origins)):
        d = ends[k] - origins[k]
        n = int(np.ceil(np.sqrt(d[0] * d[0] + d[1] * d[1]) / (0.5 * res)))
        t = np.arange(n) / n
        c = np.floor((origins[k, 0] + t * d[0] - origin[0]) / res).astype(np.int64)
        r = np.floor((origins[k, 1] + t * d[1] - origin[1]) / res).astype(np.int64)
        new = np.ones(n, dtype=bool)
        new[1:] = (r[1:] != r[:-1]) | (c[1:] != c[:-1])
        keep = new & (r >= 0) & (r < h) & (c >= 0) & (c < w)
        np.add.at(passes, (r[keep], c[keep]), 1)
        if hit[k]:
            ce = int(np.floor((ends[k, 0] - origin[0]) / res))
            re = int(np.floor((ends[k, 1] - origin[1]) / res))
            if 0 <= re < h and 0 <= ce < w:
                hits[re, ce] += 1
    return passes, hits


def classify_cells(passes: np.ndarray, hits: np.ndarray, p: RasterParams) -> np.ndarray:
    """Cell states from beam counts (see the module docstring)."""
    seen = passes + hits
    occupied = (hits >= p.min_hits) & (hits >= p.hit_share * np.maximum(seen, 1))
    cells = np.full(passes.shape, UNKNOWN, dtype=np.int8)
    cells[passes > 0] = FREE
    cells[occupied] = OCCUPIED
    return cells


def rasterise_scans(log: ScanLog, params: RasterParams | None = None) -> OccupancyGrid:
    """The occupancy grid of every beam of ``log`` (see the module docstring).

    Raises :class:`InputError` naming the log when it has no returns or the grid would exceed
    ``max_cells`` (pass a coarser ``resolution``).
    """
    p = params or RasterParams()
    scans = moving_scans(log.laser_poses, p.scan_step, p.scan_turn)
    origins, ends, hit = beams_of(log, p.max_range, scans)
    if len(origins) == 0:
        raise InputError(log.source or None, "no laser returns to build an occupancy grid from")
    pts = np.concatenate([origins, ends])
    lo = pts.min(axis=0) - p.margin
    hi = pts.max(axis=0) + p.margin
    shape = tuple(int(v) for v in np.ceil((hi - lo) / p.resolution)[::-1])
    if shape[0] * shape[1] > p.max_cells:
        raise InputError(log.source or None,
                         f"occupancy grid of {shape[1]} x {shape[0]} cells at "
                         f"{p.resolution:g} m exceeds the limit of {p.max_cells} cells; "
                         "use a coarser resolution")
    passes = np.zeros(shape, dtype=np.int32)
    hits = np.zeros(shape, dtype=np.int32)
    _count_rays(origins, ends, hit, float(lo[0]), float(lo[1]), float(p.resolution),
                passes, hits)
    return OccupancyGrid(classify_cells(passes, hits, p), p.resolution,
                         (float(lo[0]), float(lo[1])))
