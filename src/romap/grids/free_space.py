"""The free space that region finding sees on a grid: furniture and clutter taken out.

Tables, chairs and boxes standing in a room leave gaps to the walls as narrow as a door, so a
finder that cuts rooms at narrow openings would split the room around them. The building's walls
are one connected structure (with what stands against them); furniture standing free is a small
occupied blob of its own. :func:`without_clutter` turns every occupied blob (8-connected) smaller
than ``max_area`` and ``max_extent`` and thicker than a wall into free space, and so do UNKNOWN
cells enclosed by such a blob (a table's unseen inside). The segments of the clutter stay in
the segment map, where the model labels them (Other); only the region partition ignores them.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import ndimage

from romap.grids.occupancy import FREE, UNKNOWN, OccupancyGrid

_EIGHT = np.ones((3, 3), dtype=bool)


@dataclass(frozen=True)
class ClutterParams:
    """Which occupied blobs count as free-standing clutter (fixed beforehand from the sizes of
    office furniture and walls, not tuned on test maps).

    Attributes:
        max_area: blobs covering less than this may be clutter (m²). Default 4.0 (a 2 x 2 m
            table group).
        max_extent: ... and no longer than this along either axis of the grid (m). Default 3.0.
        min_thickness: ... and thicker than this (twice the largest distance from a blob cell
            to free space) (m). Default 0.3: thinner blobs are stubs of walls cut off by door
            gaps, which must keep separating rooms; tables, cupboards and boxes are thicker.
        tiny_area: blobs smaller than this are clutter whatever their thickness (chair legs,
            specks) (m²). Default 0.1.
    """

    max_area: float = 4.0
    max_extent: float = 3.0
    min_thickness: float = 0.3
    tiny_area: float = 0.1


def clutter_mask(grid: OccupancyGrid, params: ClutterParams | None = None) -> np.ndarray:
    """(H, W) bool: the cells of free-standing clutter blobs and the unknown cells they enclose."""
    p = params or ClutterParams()
    # Solid blobs: occupied cells with the unknown pockets that touch no free cell (a table's
    # unseen inside; the unknown outside the building joins the walls).
    unknown, _ = ndimage.label(grid.cells == UNKNOWN, structure=_EIGHT)
    touching = np.unique(unknown[ndimage.binary_dilation(grid.free, structure=_EIGHT)])
    pocket = (unknown > 0) & ~np.isin(unknown, touching)
    occupied = grid.occupied | pocket
    labels, n = ndimage.label(occupied, structure=_EIGHT)
    if n == 0:
        return np.zeros(grid.shape, dtype=bool)
    index = np.arange(1, n + 1)
    area = np.bincount(labels.ravel(), minlength=n + 1)[1:] * grid.resolution ** 2
    depth = ndimage.distance_transform_edt(occupied) * grid.resolution
    thickness = 2.0 * np.asarray(ndimage.maximum(depth, labels, index)) - grid.resolution
    extent = np.array([max(sl[0].stop - sl[0].start, sl[1].stop - sl[1].start)
                       for sl in ndimage.find_objects(labels)]) * grid.resolution
    clutter = (area < p.max_area) & (extent <= p.max_extent) & (
        (thickness > p.min_thickness) | (area < p.tiny_area))
    return np.concatenate([[False], clutter])[labels]


def without_clutter(grid: OccupancyGrid, params: ClutterParams | None = None) -> OccupancyGrid:
    """A copy of the grid with free-standing clutter made FREE (see the module docstring)."""
    cells = grid.cells.copy()
    mask = clutter_mask(grid, params)
    cells[mask] = FREE
    return OccupancyGrid(cells, grid.resolution, grid.origin)
