"""Region outlines: the boundary polygon of a region's cells, in metres, simplified.

The outer boundary is the longest iso-line at 0.5 of the region's cell mask (contourpy, which
matplotlib already depends on), mapped to metres, simplified by Douglas-Peucker to within one
cell and turned counter-clockwise.
"""

from __future__ import annotations

import numpy as np
from contourpy import contour_generator

from romap.grids.occupancy import OccupancyGrid
from romap.hallways.trajectory import douglas_peucker


def polygon_area(poly: np.ndarray) -> float:
    """Signed area (m²) of a polygon (K, 2): positive when counter-clockwise."""
    x, y = poly[:, 0], poly[:, 1]
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))


def drop_collinear(ring: np.ndarray) -> np.ndarray:
    """The vertices of a closed ring (K, 2) where its direction changes."""
    if len(ring) < 4:
        return ring
    before = ring - np.roll(ring, 1, axis=0)
    after = np.roll(ring, -1, axis=0) - ring
    cross = before[:, 0] * after[:, 1] - before[:, 1] * after[:, 0]
    keep = np.abs(cross) > 1e-12
    return ring[keep] if keep.sum() >= 3 else ring


def mask_outline(free: OccupancyGrid, mask: np.ndarray,
                 corner: tuple[int, int] = (0, 0)) -> np.ndarray:
    """(K, 2) counter-clockwise outline of the cells ``mask`` (not closed); (0, 2) if empty.

    ``mask`` may be a window of the grid whose cell (0, 0) is the grid's cell ``corner``.
    """
    rows, cols = np.nonzero(mask)
    if len(rows) == 0:
        return np.zeros((0, 2))
    r0, r1, c0, c1 = rows.min(), rows.max() + 1, cols.min(), cols.max() + 1
    z = np.zeros((r1 - r0 + 2, c1 - c0 + 2))
    z[1:-1, 1:-1] = mask[r0:r1, c0:c1]
    lines = contour_generator(z=z, line_type="Separate").lines(0.5)
    if not lines:
        return np.zeros((0, 2))
    ring = max(lines, key=len)
    # contour coordinates are (x = column, y = row) of the padded array
    rc = np.stack([ring[:, 1] + r0 - 1 + corner[0], ring[:, 0] + c0 - 1 + corner[1]], axis=1)
    xy = free.centre_of(rc)
    if len(xy) > 1 and np.allclose(xy[0], xy[-1]):
        xy = xy[:-1]
    xy = drop_collinear(xy)
    if len(xy) > 3:
        keep = douglas_peucker(np.concatenate([xy, xy[:1]]), free.resolution)
        xy = np.concatenate([xy, xy[:1]])[keep][:-1]
    if polygon_area(xy) < 0:
        xy = xy[::-1]
    return xy
