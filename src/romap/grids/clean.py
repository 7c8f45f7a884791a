"""Tidying a read grid the way a person reads the picture: specks away, anti-aliased rims closed.

* **Rims**: an UNKNOWN cell touching (8-neighbourhood) both an OCCUPIED and a FREE cell is the
  grey edge of an anti-aliased wall (or a wall pixel SLAM was unsure of); it becomes OCCUPIED, so
  that walls face free space directly.
* **Specks**: OCCUPIED blobs (8-connected) smaller than ``min_obstacle_cells`` are sensor noise;
  they take the state of the space around them (FREE if any neighbour is free, else UNKNOWN).
  FREE blobs smaller than ``min_free_cells`` (stray free pixels outside the building, pockets
  inside thick walls) become UNKNOWN.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import ndimage

from romap.grids.occupancy import FREE, OCCUPIED, UNKNOWN, OccupancyGrid

_EIGHT = np.ones((3, 3), dtype=bool)


@dataclass(frozen=True)
class CleanParams:
    """Parameters of :func:`clean_grid` (cells).

    Attributes:
        min_obstacle_cells: occupied blobs with fewer cells are specks. Default 4 (0.01 m² at
            0.05 m per cell: smaller than a chair leg's footprint in a SLAM map is noise).
        min_free_cells: free blobs with fewer cells are specks. Default 4.
        close_rims: turn anti-aliased rims between walls and free space into wall. Default True.
    """

    min_obstacle_cells: int = 4
    min_free_cells: int = 4
    close_rims: bool = True


def _small_blobs(mask: np.ndarray, min_cells: int) -> np.ndarray:
    """Cells of the 8-connected blobs of ``mask`` with fewer than ``min_cells`` cells."""
    if min_cells <= 1 or not mask.any():
        return np.zeros_like(mask)
    labels, n = ndimage.label(mask, structure=_EIGHT)
    sizes = np.bincount(labels.ravel(), minlength=n + 1)
    small = sizes < min_cells
    small[0] = False
    return small[labels]


def clean_grid(grid: OccupancyGrid, params: CleanParams | None = None) -> OccupancyGrid:
    """A copy of ``grid`` with rims closed and specks removed (see the module docstring)."""
    p = params or CleanParams()
    cells = grid.cells.copy()
    if p.close_rims:
        near_occ = ndimage.binary_dilation(cells == OCCUPIED, structure=_EIGHT)
        near_free = ndimage.binary_dilation(cells == FREE, structure=_EIGHT)
        cells[(cells == UNKNOWN) & near_occ & near_free] = OCCUPIED
    specks = _small_blobs(cells == OCCUPIED, p.min_obstacle_cells)
    if specks.any():
        free_around = ndimage.binary_dilation(cells == FREE, structure=_EIGHT)
        labels, _ = ndimage.label(specks, structure=_EIGHT)
        touches = np.zeros(labels.max() + 1, dtype=bool)
        touches[np.unique(labels[specks & free_around])] = True
        touches[0] = False
        cells[specks] = np.where(touches[labels[specks]], FREE, UNKNOWN)
    cells[_small_blobs(cells == FREE, p.min_free_cells)] = UNKNOWN
    return OccupancyGrid(cells, grid.resolution, grid.origin)
