"""Doorways: where two regions' free cells touch, one doorway per connected stretch.

Every pair of 4-neighbour free cells in different regions is a boundary edge. The edges of one
region pair are grouped into connected stretches (8-neighbourhood of their cells); each stretch
is a doorway with its centre (mean of the edge midpoints) and width (extent of the stretch along
its principal direction plus one cell). Junctions of two hallways are doorways too.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import ndimage

from romap.grids.occupancy import OccupancyGrid
from romap.segment_map import NO_REGION


@dataclass(frozen=True)
class Doorway:
    """An opening between two regions: centre (m), width (m), the two region ids (a < b)."""

    centre: tuple[float, float]
    width: float
    regions: tuple[int, int]


def _edges(cells: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Boundary edges: (E, 2) cell a, (E, 2) cell b (row, col), region of a, region of b."""
    firsts, seconds = [], []
    for dr, dc in ((0, 1), (1, 0)):
        a = cells[: cells.shape[0] - dr, : cells.shape[1] - dc]
        b = cells[dr:, dc:]
        r, c = np.nonzero((a != b) & (a != NO_REGION) & (b != NO_REGION))
        firsts.append(np.stack([r, c], axis=1))
        seconds.append(np.stack([r + dr, c + dc], axis=1))
    ca, cb = np.concatenate(firsts), np.concatenate(seconds)
    return ca, cb, cells[ca[:, 0], ca[:, 1]], cells[cb[:, 0], cb[:, 1]]


def _doorway(free: OccupancyGrid, rc: np.ndarray, pair: tuple[int, int]) -> Doorway:
    """The doorway of one stretch of boundary cells ``rc`` (K, 2)."""
    xy = free.centre_of(rc)
    centre = xy.mean(axis=0)
    width = free.resolution
    if len(xy) > 1:
        d = xy - centre
        _, _, vt = np.linalg.svd(d, full_matrices=False)
        along = d @ vt[0]
        width += float(along.max() - along.min())
    return Doorway((float(centre[0]), float(centre[1])), width, pair)


def find_doorways(free: OccupancyGrid, cells: np.ndarray,
                  min_width: float = 0.3) -> list[Doorway]:
    """Doorways between the regions of a cell partition (see the module docstring); stretches
    narrower than ``min_width`` (m) are noise and left out."""
    if cells.size == 0:
        return []
    ca, cb, ra, rb = _edges(cells)
    lo, hi = np.minimum(ra, rb), np.maximum(ra, rb)
    doorways = []
    for pair in sorted({(int(x), int(y)) for x, y in zip(lo, hi, strict=True)}):
        sel = (lo == pair[0]) & (hi == pair[1])
        rc = np.concatenate([ca[sel], cb[sel]])
        r0, c0 = rc.min(axis=0)
        mask = np.zeros(tuple(rc.max(axis=0) - (r0, c0) + 1), dtype=bool)
        mask[rc[:, 0] - r0, rc[:, 1] - c0] = True
        parts, _ = ndimage.label(mask, structure=np.ones((3, 3)))
        for k, sl in enumerate(ndimage.find_objects(parts), start=1):
            corner = np.array([sl[0].start + r0, sl[1].start + c0])
            local = np.argwhere(parts[sl] == k) + corner
            doorway = _doorway(free, local, pair)
            if doorway.width >= min_width:
                doorways.append(doorway)
    return doorways
