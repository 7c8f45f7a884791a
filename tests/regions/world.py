"""A tiny building drawn straight into an occupancy grid, with its wall segments."""

from __future__ import annotations

import numpy as np

from romap.grids.occupancy import FREE, OCCUPIED, UNKNOWN, OccupancyGrid
from romap.segment_map import SegmentMap

RES = 0.1


def grid_of(free_boxes: list[tuple[float, float, float, float]], size: tuple[float, float],
            res: float = RES) -> OccupancyGrid:
    """Free cells inside the boxes (x0, y0, x1, y1), occupied cells bordering them, unknown
    elsewhere; the grid spans [-1, size] in metres."""
    w, h = int((size[0] + 2) / res), int((size[1] + 2) / res)
    origin = (-1.0, -1.0)
    cells = np.full((h, w), UNKNOWN, dtype=np.int8)
    yy, xx = np.mgrid[0:h, 0:w]
    cx, cy = origin[0] + (xx + 0.5) * res, origin[1] + (yy + 0.5) * res
    free = np.zeros((h, w), dtype=bool)
    for x0, y0, x1, y1 in free_boxes:
        free |= (cx >= x0) & (cx <= x1) & (cy >= y0) & (cy <= y1)
    near = np.zeros_like(free)
    near[1:, :] |= free[:-1, :]
    near[:-1, :] |= free[1:, :]
    near[:, 1:] |= free[:, :-1]
    near[:, :-1] |= free[:, 1:]
    cells[near & ~free] = OCCUPIED
    cells[free] = FREE
    return OccupancyGrid(cells, res, origin)


def corridor_and_room() -> tuple[OccupancyGrid, SegmentMap, np.ndarray]:
    """A 20 x 2 m corridor with a 4 x 4 m room behind a 0.9 m door at x = 9.5..10.4."""
    boxes = [(0.0, 0.0, 20.0, 2.0), (9.5, 2.0, 10.4, 2.2), (8.0, 2.2, 12.0, 6.2)]
    grid = grid_of(boxes, (21.0, 7.0))
    walls = [((0, 0), (20, 0)), ((0, 2), (9.5, 2)), ((10.4, 2), (20, 2)), ((0, 0), (0, 2)),
             ((20, 0), (20, 2)), ((8, 2.2), (8, 6.2)), ((12, 2.2), (12, 6.2)),
             ((8, 6.2), (12, 6.2)), ((8, 2.2), (9.5, 2.2)), ((10.4, 2.2), (12, 2.2))]
    starts = np.array([w[0] for w in walls], dtype=float)
    ends = np.array([w[1] for w in walls], dtype=float)
    seg_map = SegmentMap.from_arrays(starts, ends, hallways=np.full(len(walls), -1))
    path = np.stack([np.linspace(1.0, 19.0, 80), np.full(80, 1.0)], axis=1)
    return grid, seg_map, path
