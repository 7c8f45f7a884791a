"""Shadows: small unknown pockets in the free space, not the unknown outside or wall insides."""

import numpy as np

from romap.grids import FREE, OCCUPIED, UNKNOWN, OccupancyGrid
from romap.grids.shadows import shadow_mask, without_shadows


def test_shadows_are_small_inner_unknown_pockets_touching_free_space() -> None:
    cells = np.full((100, 140), UNKNOWN, dtype=np.int8)
    cells[5:95, 5:135] = OCCUPIED
    cells[8:92, 8:132] = FREE                  # a room, 0.05 m cells
    cells[30:50, 30:60] = UNKNOWN              # behind a table: 1.0 x 1.5 m, touches free space
    cells[30:31, 30:60] = OCCUPIED             # the table's seen face
    cells[60:90, 70:130] = UNKNOWN             # 1.5 x 3 m = 4.5 m²: too large
    cells[5:8, 100:110] = UNKNOWN              # inside the wall: touches no free cell
    cells[0:5, 60:80] = UNKNOWN                # outside (already): reaches the edge
    cells[5:20, 60:62] = UNKNOWN               # a gap in the wall joining the outside
    grid = OccupancyGrid(cells, resolution=0.05)
    mask = shadow_mask(grid)
    assert mask[31:50, 30:60].all()
    assert mask.sum() == 19 * 30
    out = without_shadows(grid).cells
    assert np.all(out[mask] == FREE) and np.array_equal(out[~mask], cells[~mask])


def test_a_grid_without_unknown_cells_has_no_shadow() -> None:
    cells = np.full((10, 10), FREE, dtype=np.int8)
    cells[0] = OCCUPIED
    assert not shadow_mask(OccupancyGrid(cells, 0.05)).any()
