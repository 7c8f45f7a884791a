"""Segments from grids: exact positions on axis-aligned walls, one segment per straight piece,
recessed doors and jambs on their own, diagonal walls, free space on the left."""

from __future__ import annotations

import numpy as np

from romap.grids import FREE, OCCUPIED, UNKNOWN, OccupancyGrid
from romap.grids.segments import boundary_edges, chains, grid_segments


def _room(h: int = 40, w: int = 60) -> np.ndarray:
    cells = np.full((h, w), UNKNOWN, dtype=np.int8)
    cells[1:-1, 1:-1] = OCCUPIED
    cells[3:-3, 3:-3] = FREE
    return cells


def _as_set(seg_map) -> set[tuple[float, ...]]:
    return {tuple(np.round(np.concatenate([s, e]), 6)) for s, e in zip(seg_map.starts,
                                                                     seg_map.ends, strict=True)}


def test_room_gives_its_four_inner_walls_exactly() -> None:
    grid = OccupancyGrid(_room(), resolution=0.05, origin=(1.0, 2.0))
    segs = grid_segments(grid)
    x0, x1, y0, y1 = 1.0 + 3 * 0.05, 1.0 + 57 * 0.05, 2.0 + 3 * 0.05, 2.0 + 37 * 0.05
    # Counter-clockwise around the free space: free on the left of every segment.
    assert _as_set(segs) == {tuple(np.round(v, 6)) for v in (
        (x0, y0, x1, y0), (x1, y0, x1, y1), (x1, y1, x0, y1), (x0, y1, x0, y0))}


def test_free_space_is_on_the_left() -> None:
    cells = _room()
    cells[15:25, 20:30] = OCCUPIED  # a pillar: its faces run clockwise around it
    grid = OccupancyGrid(cells, resolution=0.1)
    segs = grid_segments(grid)
    d = segs.directions
    probe = segs.midpoints + 0.02 * np.stack([-d[:, 1], d[:, 0]], axis=1)
    rc = grid.cell_of(probe)
    assert np.all(grid.cells[rc[:, 0], rc[:, 1]] == FREE)
    assert len(segs) == 8


def test_recessed_door_and_jambs_are_their_own_segments() -> None:
    cells = np.full((40, 80), UNKNOWN, dtype=np.int8)
    cells[1:-1, 1:-1] = OCCUPIED
    cells[4:-4, 4:-4] = FREE   # walls 3 cells thick, inner faces at 4 and 76 cells
    cells[2:4, 30:48] = FREE   # the bottom wall steps back 2 cells for 18 cells: a door recess
    segs = grid_segments(OccupancyGrid(cells, resolution=0.05))
    bottom = segs.subset((np.abs(segs.directions[:, 1]) < 0.1) & (segs.midpoints[:, 1] < 0.5))
    assert sorted(np.round(bottom.lengths, 6)) == [0.9, 1.3, 1.4]  # 26, 18, 28 cells
    door = bottom.subset(np.isclose(bottom.lengths, 0.9))
    assert np.allclose(door.starts[:, 1], 0.1) and np.allclose(door.ends[:, 1], 0.1)
    jambs = segs.subset((np.abs(segs.directions[:, 0]) < 0.1) & (segs.midpoints[:, 1] < 0.3))
    assert len(jambs) == 2 and np.allclose(jambs.lengths, 0.1)
    assert np.allclose(sorted(jambs.midpoints[:, 0]), [1.5, 2.4])


def test_diagonal_wall_is_one_segment_per_face() -> None:
    h = w = 120
    cells = np.full((h, w), FREE, dtype=np.int8)
    cells[0, :] = cells[-1, :] = cells[:, 0] = cells[:, -1] = OCCUPIED
    angle = np.deg2rad(30.0)
    t = np.linspace(0, 70, 2000)
    rr = np.round(20 + t * np.sin(angle)).astype(int)
    cc = np.round(20 + t * np.cos(angle)).astype(int)
    cells[rr, cc] = OCCUPIED  # a one-cell-thick line, cells touching at corners
    segs = grid_segments(OccupancyGrid(cells, resolution=0.05))
    inner = segs.subset(segs.lengths > 1.0)
    inner = inner.subset((inner.midpoints > 0.2).all(axis=1) & (inner.midpoints < 5.8).all(axis=1))
    assert len(inner) == 2  # both faces of the thin wall, each one segment
    ang = np.degrees(np.arctan2(inner.directions[:, 1], inner.directions[:, 0])) % 180
    assert np.allclose(ang, 30.0, atol=1.0)
    assert np.allclose(inner.lengths, 3.5, rtol=0.05)


def test_cells_touching_at_a_corner_stay_one_chain() -> None:
    free = np.ones((4, 4), dtype=bool)
    occupied = np.zeros((4, 4), dtype=bool)
    occupied[1, 1] = occupied[2, 2] = True
    free &= ~occupied
    starts, ends = boundary_edges(free, occupied)
    assert len(starts) == 8
    found = chains(starts, ends, 4)
    assert len(found) == 1 and found[0][1] and len(found[0][0]) == 8


def test_short_pieces_and_empty_grids() -> None:
    cells = np.full((10, 10), FREE, dtype=np.int8)
    cells[5, 5] = OCCUPIED  # one cell: four faces of 0.05 m, below min_length 0.1
    assert len(grid_segments(OccupancyGrid(cells, resolution=0.05))) == 0
    assert len(grid_segments(OccupancyGrid(np.full((3, 3), FREE), resolution=0.05))) == 0
