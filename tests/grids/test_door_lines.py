"""Door lines across wall gaps: found from collinear faces, closed for the partition, so rooms
behind doors wider than the clearance rule's 1.1 m are separate regions with one doorway."""

from __future__ import annotations

import numpy as np
import pytest
from scipy import ndimage

from romap.grids.door_lines import DoorLineParams, close_lines, door_lines
from romap.grids.mapping import GridParams, regions_of
from romap.grids.occupancy import OCCUPIED, OccupancyGrid
from romap.grids.segments import grid_segments
from romap.segment_map import SegmentMap
from tests.regions.world import grid_of


def _two_rooms(gap: float, res: float = 0.05) -> OccupancyGrid:
    """Two 5 x 5 m rooms side by side, the 0.2 m wall between them open over ``gap`` m."""
    lo, hi = 2.5 - gap / 2, 2.5 + gap / 2
    return grid_of([(0.0, 0.0, 5.0, 5.0), (5.0, lo, 5.2, hi), (5.2, 0.0, 10.2, 5.0)],
                   (11.0, 6.0), res)


def test_a_double_door_gives_a_line_on_each_face_of_the_wall() -> None:
    grid = _two_rooms(1.8)
    lines = door_lines(grid, grid_segments(grid))
    assert len(lines) == 2
    xs = sorted(float(np.mean(line[:, 0])) for line in lines)
    assert abs(xs[0] - 5.0) < 0.06 and abs(xs[1] - 5.2) < 0.06
    for line in lines:
        assert sorted(line[:, 1]) == pytest.approx([1.6, 3.4], abs=0.06)


def test_gaps_wider_than_max_gap_or_across_a_wall_are_not_doors() -> None:
    assert len(door_lines(_two_rooms(3.0), grid_segments(_two_rooms(3.0)))) == 0
    # the two faces of a wall with a 1.5 m gap, and a 0.2 m wall standing across the gap
    grid = grid_of([(0.0, 0.0, 10.0, 5.0)], (11.0, 6.0), 0.05)
    cells = grid.cells.copy()
    xy = grid.centre_of(np.argwhere(np.ones(grid.shape, bool))).reshape(*grid.shape, 2)
    cells[(np.abs(xy[..., 0] - 5.0) < 0.1) & (xy[..., 1] < 3.0)] = OCCUPIED
    blocked = OccupancyGrid(cells, grid.resolution, grid.origin)
    faces = SegmentMap.from_arrays(np.array([[2.0, 1.0], [5.75, 1.0], [8.0, 1.2], [4.25, 1.2]]),
                                   np.array([[4.25, 1.0], [8.0, 1.0], [5.75, 1.2], [2.0, 1.2]]))
    assert len(door_lines(blocked, faces)) == 0
    assert len(door_lines(grid, faces)) == 2  # the same faces with the gap open
    # one face alone (no partner on the wall's other face) is no door line
    assert len(door_lines(grid, faces.subset([0, 1]))) == 0


def test_a_closed_line_cuts_four_connected_free_space() -> None:
    grid = _two_rooms(1.8, res=0.1)
    lines = np.array([[[5.1, 1.6], [5.1, 3.4]]])
    closed_grid, closed = close_lines(grid, lines)
    assert closed.sum() >= 18 and np.all(grid.free[closed])
    _, n = ndimage.label(closed_grid.free, structure=ndimage.generate_binary_structure(2, 1))
    assert n == 2


def test_rooms_behind_a_double_door_are_two_regions_with_one_doorway() -> None:
    grid = _two_rooms(1.8)
    seg_map = grid_segments(grid)
    left, right = tuple(grid.cell_of((2.5, 2.5))), tuple(grid.cell_of((7.5, 2.5)))
    found = regions_of(grid, seg_map)
    assert found.cells[left] != found.cells[right]
    assert len(found.doorways) == 1
    assert np.hypot(found.doorways[0].centre[0] - 5.1, found.doorways[0].centre[1] - 2.5) < 0.2
    # without door lines the clearance rule alone joins the rooms through the 1.8 m gap
    joined = regions_of(grid, seg_map, GridParams(doors=DoorLineParams(max_gap=0.0)))
    assert joined.cells[left] == joined.cells[right]
