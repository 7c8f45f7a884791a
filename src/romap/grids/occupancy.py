"""The occupancy grid type shared by grid readers, scan rasterising and region finding.

Cells are stored with row 0 at the *bottom* (smallest y), so that cell ``(row, col)`` has its
centre at ``origin + ((col + 0.5) * resolution, (row + 0.5) * resolution)`` in metres. Image
readers (ROS map_server, whose image row 0 is the top) flip rows on the way in.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

#: Cell states.
UNKNOWN, FREE, OCCUPIED = -1, 0, 1


@dataclass(frozen=True)
class OccupancyGrid:
    """A 2-D grid of FREE / OCCUPIED / UNKNOWN cells in the map frame.

    Attributes:
        cells: (H, W) int8 array of cell states, row 0 at the smallest y.
        resolution: cell size in metres (> 0).
        origin: (x, y) in metres of the outer corner of cell (0, 0).
    """

    cells: np.ndarray
    resolution: float
    origin: tuple[float, float] = (0.0, 0.0)

    def __post_init__(self) -> None:
        cells = np.asarray(self.cells, dtype=np.int8)
        if cells.ndim != 2:
            msg = f"an occupancy grid needs a 2-D cell array, got shape {cells.shape}"
            raise ValueError(msg)
        if not (np.isfinite(self.resolution) and self.resolution > 0):
            msg = f"grid resolution must be a positive number of metres, got {self.resolution}"
            raise ValueError(msg)
        object.__setattr__(self, "cells", cells)
        object.__setattr__(self, "origin", (float(self.origin[0]), float(self.origin[1])))

    @property
    def shape(self) -> tuple[int, int]:
        """(rows, columns)."""
        return self.cells.shape  # type: ignore[return-value]

    @property
    def free(self) -> np.ndarray:
        """(H, W) bool mask of free cells."""
        return self.cells == FREE

    @property
    def occupied(self) -> np.ndarray:
        """(H, W) bool mask of occupied cells."""
        return self.cells == OCCUPIED

    def cell_of(self, points: np.ndarray) -> np.ndarray:
        """(..., 2) metres -> (..., 2) integer (row, col); may fall outside the grid."""
        p = (np.asarray(points, dtype=float) - np.asarray(self.origin)) / self.resolution
        return np.floor(p[..., ::-1]).astype(np.int64)

    def centre_of(self, cells: np.ndarray) -> np.ndarray:
        """(..., 2) integer (row, col) -> (..., 2) cell centres in metres."""
        rc = np.asarray(cells, dtype=float)
        return np.asarray(self.origin) + (rc[..., ::-1] + 0.5) * self.resolution

    def inside(self, cells: np.ndarray) -> np.ndarray:
        """(...,) bool: which (row, col) pairs lie in the grid."""
        rc = np.asarray(cells)
        h, w = self.shape
        return (rc[..., 0] >= 0) & (rc[..., 0] < h) & (rc[..., 1] >= 0) & (rc[..., 1] < w)
