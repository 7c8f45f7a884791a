"""Grid tidying: specks removed, anti-aliased rims made wall, real obstacles kept."""

import numpy as np

from romap.grids import FREE, OCCUPIED, UNKNOWN, OccupancyGrid
from romap.grids.clean import CleanParams, clean_grid


def test_specks_go_obstacles_and_walls_stay() -> None:
    cells = np.full((20, 20), FREE, dtype=np.int8)
    cells[0, :] = OCCUPIED           # a wall
    cells[10, 10] = OCCUPIED          # a one-cell speck
    cells[5:7, 5:7] = OCCUPIED        # a 2 x 2 obstacle (4 cells): kept
    cells[15, 15] = UNKNOWN
    out = clean_grid(OccupancyGrid(cells, 0.05)).cells
    assert out[10, 10] == FREE
    assert np.all(out[5:7, 5:7] == OCCUPIED) and np.all(out[0] == OCCUPIED)


def test_rims_between_wall_and_free_become_wall() -> None:
    cells = np.full((10, 10), FREE, dtype=np.int8)
    cells[:, 0] = OCCUPIED
    cells[:, 1] = UNKNOWN             # anti-aliased grey beside the wall
    cells[:, 8:] = UNKNOWN            # unknown space not touching the wall
    out = clean_grid(OccupancyGrid(cells, 0.05)).cells
    assert np.all(out[:, 1] == OCCUPIED) and np.all(out[:, 8:] == UNKNOWN)
    kept = clean_grid(OccupancyGrid(cells, 0.05), CleanParams(close_rims=False)).cells
    assert np.all(kept[:, 1] == UNKNOWN)


def test_stray_free_pixels_outside_become_unknown() -> None:
    cells = np.full((10, 10), UNKNOWN, dtype=np.int8)
    cells[2, 2] = FREE
    cells[5:9, 5:9] = FREE
    out = clean_grid(OccupancyGrid(cells, 0.05)).cells
    assert out[2, 2] == UNKNOWN and np.all(out[5:9, 5:9] == FREE)
