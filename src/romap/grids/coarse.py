"""Region finding at a working resolution: fine grids coarsened by an integer factor, and the
regions found carried back to every fine free cell.

Regions need cells small against a door (0.8 m), not the 2-5 cm of a fine SLAM map; region
finding costs grow with the number of cells, so grids finer than ``working_resolution`` (0.1 m:
8 cells across the narrowest door, fixed beforehand) are coarsened by the largest integer factor
that keeps cells at most that size. A coarse cell is OCCUPIED if any of its fine cells is (thin
walls stay closed), else FREE if any is free, else UNKNOWN. Back on the fine grid every free cell
takes its coarse cell's region, or, where that cell has none, the region of the nearest fine
free cell that has one.
"""

from __future__ import annotations

import numpy as np
from scipy import ndimage

from romap.grids.occupancy import FREE, OCCUPIED, UNKNOWN, OccupancyGrid
from romap.segment_map import NO_REGION

#: Coarsest cell size region finding works at (m).
WORKING_RESOLUTION = 0.1


def coarsening_factor(resolution: float, working: float = WORKING_RESOLUTION) -> int:
    """The largest integer k >= 1 with k * resolution <= working (with a little slack)."""
    return max(1, int(np.floor(working / resolution + 1e-6)))


def coarsen(grid: OccupancyGrid, factor: int) -> OccupancyGrid:
    """The grid with ``factor`` x ``factor`` blocks of cells as one cell (see module docstring);
    a partial block at the top or right edge counts as a whole one."""
    if factor == 1:
        return grid
    h, w = grid.shape
    hh, ww = -(-h // factor), -(-w // factor)
    padded = np.full((hh * factor, ww * factor), UNKNOWN, dtype=np.int8)
    padded[:h, :w] = grid.cells
    blocks = padded.reshape(hh, factor, ww, factor)
    cells = np.full((hh, ww), UNKNOWN, dtype=np.int8)
    cells[(blocks == FREE).any(axis=(1, 3))] = FREE
    cells[(blocks == OCCUPIED).any(axis=(1, 3))] = OCCUPIED
    return OccupancyGrid(cells, grid.resolution * factor, grid.origin)


def refine_labels(coarse_labels: np.ndarray, fine: OccupancyGrid, factor: int) -> np.ndarray:
    """(H, W) region id of every fine free cell (``NO_REGION`` elsewhere), from the (h, w)
    region ids of the coarse cells."""
    h, w = fine.shape
    labels = np.repeat(np.repeat(coarse_labels, factor, axis=0), factor, axis=1)[:h, :w]
    labels = np.where(fine.free, labels, NO_REGION)
    missing = fine.free & (labels == NO_REGION)
    if missing.any() and (labels != NO_REGION).any():
        _, (rows, cols) = ndimage.distance_transform_edt(labels == NO_REGION,
                                                         return_indices=True)
        labels[missing] = labels[rows[missing], cols[missing]]
    return labels
