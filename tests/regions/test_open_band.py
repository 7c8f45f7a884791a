"""is_open_band: a corridor is one free band walled along both sides; a row of rooms joined by
doors, or a band beside furniture in a big room, is not."""

from __future__ import annotations

import numpy as np

from romap.grids.occupancy import OCCUPIED, OccupancyGrid
from romap.hallways.detect import Hallway
from romap.hallways.trajectory import make_run
from romap.regions.open_band import is_open_band, open_share, wall_share
from romap.segment_map import HallwayFrame
from tests.regions.world import grid_of


def _band(y0: float, y1: float, length: float = 20.0) -> Hallway:
    """The hallway along x between y0 and y1, from 0 to ``length``."""
    pts = np.stack([np.linspace(0.0, length, 50), np.full(50, 0.5 * (y0 + y1))], axis=1)
    frame = HallwayFrame((0.0, 0.5 * (y0 + y1)), (1.0, 0.0), y1 - y0)
    return Hallway(frame, (0.0, length), make_run(pts))


def _with_walls(grid: OccupancyGrid, xs: list[float], door: tuple[float, float]) -> OccupancyGrid:
    """Walls 0.2 m thick across the grid at each x, open between door[0] and door[1] in y."""
    cells = grid.cells.copy()
    xy = grid.centre_of(np.argwhere(np.ones(grid.shape, bool))).reshape(*grid.shape, 2)
    for x in xs:
        across = (np.abs(xy[..., 0] - x) < 0.1) & ~((xy[..., 1] > door[0]) & (xy[..., 1] < door[1]))
        cells[across & grid.free] = OCCUPIED
    return OccupancyGrid(cells, grid.resolution, grid.origin)


def test_a_corridor_is_an_open_band() -> None:
    grid = grid_of([(0.0, 0.0, 20.0, 2.0)], (21.0, 3.0))
    hallway = _band(0.0, 2.0)
    assert open_share(hallway, grid) > 0.99
    assert wall_share(hallway, grid) > 0.99
    assert is_open_band(hallway, grid)


def test_walls_one_cell_thick_count_when_the_width_overshoots_them() -> None:
    # walls of one 0.1 m cell; the hallway's width measured 0.16 m wider than the free band
    grid = grid_of([(0.0, 0.0, 20.0, 2.0), (0.0, 2.1, 20.0, 4.0), (0.0, -2.0, 20.0, -0.1)],
                   (21.0, 5.0))
    assert wall_share(_band(-0.08, 2.08), grid) > 0.95


def test_a_row_of_rooms_joined_by_doors_is_not() -> None:
    grid = _with_walls(grid_of([(0.0, 0.0, 20.0, 4.0)], (21.0, 5.0)), [5.0, 10.0, 15.0],
                       (1.5, 2.5))
    hallway = _band(0.0, 4.0)
    # the centre line runs through the doors, the quarter lines hit the walls between rooms
    assert open_share(hallway, grid) < 0.5
    assert not is_open_band(hallway, grid)


def test_a_band_with_a_wall_on_one_side_only_is_not() -> None:
    grid = grid_of([(0.0, 0.0, 20.0, 8.0)], (21.0, 9.0))  # a hall; the band is its bottom
    hallway = _band(0.0, 3.0)
    assert open_share(hallway, grid) > 0.99
    assert wall_share(hallway, grid) < 0.1
    assert not is_open_band(hallway, grid)
