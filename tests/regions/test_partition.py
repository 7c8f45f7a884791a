"""partition_cells: small free pieces join the region they share most boundary with."""

from __future__ import annotations

import numpy as np

from romap.grids.occupancy import OCCUPIED, OccupancyGrid
from romap.hallways.detect import Hallway
from romap.hallways.trajectory import make_run
from romap.regions import find_regions
from romap.regions.partition import NO_CELL_REGION, hallway_cells, join_by_boundary
from romap.segment_map import HallwayFrame, SegmentMap
from tests.regions.world import grid_of


def test_join_by_boundary_takes_the_region_with_most_contacts() -> None:
    cells = np.array([[0, 0, 0, 1],
                      [-1, -1, -1, 1],
                      [-1, -1, -1, 1],
                      [2, -1, -1, -1]])
    pieces = np.where(cells == NO_CELL_REGION, 1, 0)
    pieces[3, 3] = 2  # a second piece touching regions 1 (above) and 2 never: only 1
    out = join_by_boundary(cells, pieces, 2)
    # piece 1 touches region 0 three times, region 1 twice, region 2 twice
    assert np.all(out[(pieces == 1)] == 0)
    assert out[3, 3] == 1
    assert np.array_equal(out[pieces == 0], cells[pieces == 0])


def test_join_by_boundary_leaves_isolated_pieces_unlabelled() -> None:
    cells = np.array([[0, 0, -1, -1]])
    pieces = np.array([[0, 0, 0, 1]])
    out = join_by_boundary(cells, pieces, 1)
    assert out[0, 3] == NO_CELL_REGION


def _door_leaf_building() -> tuple[OccupancyGrid, SegmentMap, np.ndarray, np.ndarray]:
    """A corridor and a room behind a 0.9 m door whose leaf stands open into the room beside
    its hinge, leaving a 0.4 x 0.9 m pocket between the leaf and the corridor wall."""
    grid = grid_of([(0.0, 0.0, 20.0, 2.0), (8.5, 2.0, 9.4, 2.2), (8.0, 2.2, 12.0, 6.2)],
                   (21.0, 7.0))
    cells = grid.cells.copy()
    xy = grid.centre_of(np.argwhere(np.ones(grid.shape, dtype=bool))).reshape(*grid.shape, 2)
    leaf = (np.abs(xy[..., 0] - 8.45) < 0.06) & (xy[..., 1] > 2.2) & (xy[..., 1] < 3.1)
    cells[leaf] = OCCUPIED
    pocket = (xy[..., 0] > 8.0) & (xy[..., 0] < 8.38) & (xy[..., 1] > 2.2) & (xy[..., 1] < 3.0)
    walls = [((0, 0), (20, 0)), ((0, 2), (8.5, 2)), ((9.4, 2), (20, 2)), ((0, 0), (0, 2)),
             ((20, 0), (20, 2)), ((8, 2.2), (8, 6.2)), ((12, 2.2), (12, 6.2)),
             ((8, 6.2), (12, 6.2)), ((9.4, 2.2), (12, 2.2)), ((8.4, 2.2), (8.4, 3.1)),
             ((8.5, 2.2), (8.5, 3.1))]
    seg_map = SegmentMap.from_arrays(np.array([w[0] for w in walls], dtype=float),
                                     np.array([w[1] for w in walls], dtype=float),
                                     hallways=np.full(len(walls), -1))
    path = np.stack([np.linspace(1.0, 19.0, 80), np.full(80, 1.0)], axis=1)
    free = OccupancyGrid(cells, grid.resolution, grid.origin)
    return free, seg_map, path, pocket & free.free


def test_pocket_behind_a_door_leaf_joins_the_room_and_the_door_has_one_doorway() -> None:
    free, seg_map, path, pocket = _door_leaf_building()
    assert pocket.sum() >= 20
    result = find_regions(free, seg_map, path)
    (rr, rc), (cr, cc) = free.cell_of(np.array([[10.0, 4.0], [10.0, 1.0]]))
    room, corridor = result.cells[rr, rc], result.cells[cr, cc]
    assert room != corridor
    assert np.all(result.cells[pocket] == room)
    between = [d for d in result.doorways if set(d.regions) == {int(room), int(corridor)}]
    assert len(between) == 1
    assert abs(between[0].centre[0] - 8.95) < 0.3


def test_a_hallway_keeps_the_largest_piece_of_its_box() -> None:
    # a corridor whose box reaches past a closed line at x = 15 into a second piece
    grid = grid_of([(0.0, 0.0, 20.0, 2.0)], (21.0, 3.0))
    cells = grid.cells.copy()
    xy = grid.centre_of(np.argwhere(np.ones(grid.shape, bool))).reshape(*grid.shape, 2)
    cells[(np.abs(xy[..., 0] - 15.0) < 0.06) & grid.free] = OCCUPIED
    free = OccupancyGrid(cells, grid.resolution, grid.origin)
    pts = np.stack([np.linspace(0.0, 20.0, 50), np.full(50, 1.0)], axis=1)
    hallway = Hallway(HallwayFrame((0.0, 1.0), (1.0, 0.0), 2.0), (0.0, 20.0), make_run(pts))
    out = hallway_cells(free, [hallway], 0.0)
    assert np.all(out[free.free & (xy[..., 0] < 14.9)] == 0)
    assert np.all(out[free.free & (xy[..., 0] > 15.1)] == NO_CELL_REGION)
