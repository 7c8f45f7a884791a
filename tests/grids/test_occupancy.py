"""The grid's cell <-> metre conventions."""

import numpy as np
import pytest

from romap.grids import FREE, OCCUPIED, UNKNOWN, OccupancyGrid


def test_cell_centres_follow_bottom_left_origin() -> None:
    grid = OccupancyGrid(np.zeros((3, 4)), resolution=0.5, origin=(1.0, -2.0))
    assert np.allclose(grid.centre_of(np.array([0, 0])), [1.25, -1.75])
    assert np.allclose(grid.centre_of(np.array([2, 3])), [2.75, -0.75])
    points = grid.centre_of(np.array([[1, 2], [2, 0]]))
    assert np.array_equal(grid.cell_of(points), [[1, 2], [2, 0]])
    assert list(grid.inside(np.array([[0, 0], [3, 0], [0, -1]]))) == [True, False, False]


def test_masks_and_bad_grids() -> None:
    grid = OccupancyGrid(np.array([[FREE, OCCUPIED, UNKNOWN]]), resolution=0.05)
    assert grid.free.tolist() == [[True, False, False]]
    assert grid.occupied.tolist() == [[False, True, False]]
    with pytest.raises(ValueError, match="positive"):
        OccupancyGrid(np.zeros((2, 2)), resolution=0.0)
    with pytest.raises(ValueError, match="2-D"):
        OccupancyGrid(np.zeros(4), resolution=1.0)
