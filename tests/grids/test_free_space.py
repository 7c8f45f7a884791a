"""Clutter taken out of the free space for region finding; walls, wall stubs and unknown kept."""

import numpy as np

from romap.grids import FREE, OCCUPIED, UNKNOWN, OccupancyGrid
from romap.grids.free_space import ClutterParams, clutter_mask, without_clutter


def _room() -> np.ndarray:
    cells = np.full((80, 120), UNKNOWN, dtype=np.int8)
    cells[2:-2, 2:-2] = OCCUPIED
    cells[5:-5, 5:-5] = FREE            # 0.05 m cells: a 5.5 x 3.5 m room, 0.15 m walls
    return cells


def test_free_standing_furniture_goes_walls_and_stubs_stay() -> None:
    cells = _room()
    cells[30:46, 40:60] = OCCUPIED      # a 1.0 x 0.8 m table
    cells[31:45, 41:59] = UNKNOWN       # whose inside was never seen
    cells[10:12, 80:82] = OCCUPIED      # a chair leg (4 cells)
    cells[50:70, 100:103] = OCCUPIED    # a 1 m wall stub, 0.15 m thick, standing free
    cells[5:20, 20:32] = OCCUPIED       # a cupboard against the wall: part of the walls
    grid = OccupancyGrid(cells, resolution=0.05)
    mask = clutter_mask(grid)
    assert mask[30:46, 40:60].all() and mask[10:12, 80:82].all()
    assert not mask[50:70, 100:103].any() and not mask[5:20, 20:32].any()
    assert not mask[:2].any() and not mask[2:5].any()
    out = without_clutter(grid).cells
    assert np.all(out[mask] == FREE) and np.array_equal(out[~mask], cells[~mask])


def test_large_blobs_are_not_clutter() -> None:
    cells = _room()
    cells[20:60, 20:100] = OCCUPIED     # 4 x 2 m: more than max_area, a block of the building
    grid = OccupancyGrid(cells, resolution=0.05)
    assert not clutter_mask(grid).any()
    assert clutter_mask(grid, ClutterParams(max_area=10.0, max_extent=5.0))[30, 30]
