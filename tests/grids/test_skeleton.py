"""Corridors from the medial axis: curved corridors found, rooms and rows of rooms not."""

import numpy as np
import pytest

from romap.grids import FREE, OCCUPIED, UNKNOWN, OccupancyGrid
from romap.grids.skeleton import _crossings, corridor_paths, corridor_runs, prune_spurs
from romap.hallways.trajectory import TrajectoryParams

pytest.importorskip("skimage")

RES = 0.1


def _grid(free: np.ndarray) -> OccupancyGrid:
    """Free cells as given, a one-cell occupied rim around them, unknown beyond."""
    from scipy import ndimage  # noqa: PLC0415

    cells = np.full(free.shape, UNKNOWN, dtype=np.int8)
    cells[ndimage.binary_dilation(free, structure=np.ones((3, 3)))] = OCCUPIED
    cells[free] = FREE
    return OccupancyGrid(cells, RES)


def _arc_corridor(radius: float = 25.0, width: float = 2.0, turn_deg: float = 90.0):
    """A corridor along a quarter circle about (1, 1) m: its free mask and the arc."""
    n = int((radius + width + 2) / RES)
    rr, cc = np.mgrid[0:n, 0:n]
    x, y = (cc + 0.5) * RES - 1.0, (rr + 0.5) * RES - 1.0
    rho, phi = np.hypot(x, y), np.degrees(np.arctan2(y, x))
    return (np.abs(rho - radius) < width / 2) & (phi > 0) & (phi < turn_deg)


def test_a_curved_corridor_is_one_path_along_its_middle() -> None:
    grid = _grid(_arc_corridor())
    paths = corridor_paths(grid)
    assert len(paths) == 1
    rho = np.hypot(*(paths[0] - 1.0).T)          # about the arc's centre
    inner = np.abs(rho - 25.0)[len(rho) // 20:-len(rho) // 20]
    assert np.all(inner < 0.15)                   # on the middle line, within a cell and a half
    assert np.all(np.abs(rho - 25.0) < 0.35)      # the ends bend a little towards the corners
    assert len(paths[0]) * RES > 0.8 * 25.0 * np.pi / 2
    runs = corridor_runs(grid, TrajectoryParams(min_run_length=5.0))
    assert len(runs) >= 3                          # a quarter circle: several straight runs
    for run in runs:
        normal = np.array([-run.axis[1], run.axis[0]])
        assert np.max(np.abs((run.points - run.centre) @ normal)) < 0.5


def test_rooms_and_rows_of_rooms_give_no_corridor() -> None:
    room = np.zeros((80, 80), dtype=bool)
    room[10:70, 10:60] = True                       # 6 x 5 m room
    assert corridor_paths(_grid(room)) == []
    row = np.zeros((60, 330), dtype=bool)           # five 4 x 4 m rooms joined by 0.8 m doors
    for k in range(5):
        row[10:50, 10 + 64 * k:50 + 64 * k] = True
        if k:
            row[26:34, 64 * k - 14:64 * k + 10] = True
    assert corridor_paths(_grid(row)) == []


def test_a_straight_corridor_with_doors_and_stubs_stays_one_path() -> None:
    free = np.zeros((80, 300), dtype=bool)
    free[30:50, 10:290] = True                      # 28 x 2 m corridor
    for x in range(30, 280, 40):
        free[50:75, x:x + 9] = True                 # 0.9 m doors into narrow rooms
    paths = corridor_paths(_grid(free))
    assert len(paths) == 1
    assert np.all(np.abs(paths[0][:, 1] - 4.0) < 0.15)
    assert np.ptp(paths[0][:, 0]) > 20.0


def test_crossings_count_arms_not_neighbours() -> None:
    stair = np.zeros((5, 6), dtype=bool)
    stair[2, 0:3] = True
    stair[1, 2:6] = True                            # a diagonal step: cells with 3 neighbours
    assert _crossings(stair).max() == 2
    tee = np.zeros((7, 7), dtype=bool)
    tee[3, :] = True
    tee[:3, 3] = True
    assert _crossings(tee)[3, 3] == 3


def test_prune_spurs_removes_short_stubs_and_keeps_the_line_whole() -> None:
    line = np.zeros((20, 40), dtype=bool)
    line[10, 2:38] = True
    spur = line.copy()
    spur[11:15, 20] = True                          # a 4-cell stub
    assert np.array_equal(prune_spurs(spur, 6), line)
    long_arm = line.copy()
    long_arm[11:19, 20] = True                      # 8 cells: longer than 6, kept
    assert np.array_equal(prune_spurs(long_arm, 6), long_arm)


def test_without_scikit_image_the_error_says_what_to_install(monkeypatch) -> None:
    import sys  # noqa: PLC0415

    from romap.errors import RomapError  # noqa: PLC0415

    monkeypatch.setitem(sys.modules, "skimage.morphology", None)
    with pytest.raises(RomapError, match=r"romap\[grids\]"):
        corridor_paths(_grid(_arc_corridor()))
