"""Shadows in ray-cast grids: small unknown pockets inside the free space, made free.

In a map ray-cast from scans, everything a beam never crossed is UNKNOWN: behind a table or a
cupboard seen from one side, behind a person, beside a door leaf. Such a shadow narrows the free
space of a room as a wall would, and a region finder that cuts rooms at narrow openings cuts the
room there. A shadow is an unknown pocket (8-connected) that touches free space, does not reach
the grid's edge and covers less than ``max_area``; the unknown outside the building and unseen
rooms are larger or reach the edge. :func:`without_shadows` makes shadows FREE for the region
partition only (the region of every free cell of the grid as read is what the user gets).
"""

from __future__ import annotations

import numpy as np
from scipy import ndimage

from romap.grids.occupancy import FREE, UNKNOWN, OccupancyGrid

_EIGHT = np.ones((3, 3), dtype=bool)

#: Unknown pockets smaller than this (m²) are shadows. 4 m², the largest free-standing furniture
#: group of the clutter rule (grids/free_space.py): a shadow is no larger than what casts it.
MAX_SHADOW_AREA = 4.0


def shadow_mask(grid: OccupancyGrid, max_area: float = MAX_SHADOW_AREA) -> np.ndarray:
    """(H, W) bool: the cells of the grid's shadows (see the module docstring)."""
    unknown, n = ndimage.label(grid.cells == UNKNOWN, structure=_EIGHT)
    if n == 0:
        return np.zeros(grid.shape, dtype=bool)
    small = np.bincount(unknown.ravel(), minlength=n + 1) * grid.resolution ** 2 < max_area
    touching = np.zeros(n + 1, dtype=bool)
    touching[np.unique(unknown[ndimage.binary_dilation(grid.free, structure=_EIGHT)])] = True
    edge = np.unique(np.concatenate([unknown[0], unknown[-1], unknown[:, 0], unknown[:, -1]]))
    shadow = small & touching
    shadow[edge] = False
    shadow[0] = False
    return shadow[unknown]


def without_shadows(grid: OccupancyGrid, max_area: float = MAX_SHADOW_AREA) -> OccupancyGrid:
    """A copy of the grid with its shadows made FREE."""
    cells = grid.cells.copy()
    cells[shadow_mask(grid, max_area)] = FREE
    return OccupancyGrid(cells, grid.resolution, grid.origin)
