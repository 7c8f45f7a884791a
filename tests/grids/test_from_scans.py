"""Ray-casting scans into an occupancy grid: kernel against the numpy reference, a square room."""

from __future__ import annotations

import numpy as np
import pytest

from romap.errors import InputError
from romap.grids.from_scans import (
    RasterParams,
    _count_rays,
    beams_of,
    count_rays_numpy,
    moving_scans,
    rasterise_scans,
)
from romap.grids.occupancy import FREE, OCCUPIED, UNKNOWN
from tests.scans.raycast import scan_log

ROOM = np.array([[0, 0, 6, 0], [6, 0, 6, 4], [6, 4, 0, 4], [0, 4, 0, 0]], dtype=float)


def test_kernel_matches_numpy_reference() -> None:
    rng = np.random.default_rng(4)
    origins = rng.uniform(-1.0, 6.0, size=(200, 2))
    ends = origins + rng.normal(0.0, 3.0, size=(200, 2))  # some leave the grid
    hit = rng.random(200) < 0.8
    shape, origin, res = (40, 50), (0.0, 0.0), 0.13
    passes = np.zeros(shape, dtype=np.int32)
    hits = np.zeros(shape, dtype=np.int32)
    _count_rays(origins, ends, hit, origin[0], origin[1], res, passes, hits)
    ref_passes, ref_hits = count_rays_numpy(origins, ends, hit, origin=origin, res=res,
                                            shape=shape)
    np.testing.assert_array_equal(passes, ref_passes)
    np.testing.assert_array_equal(hits, ref_hits)
    assert passes.sum() > 1000 and hits.sum() > 30  # the test covers both counts


def test_square_room() -> None:
    poses = np.array([[2.0, 2.0, 0.0], [4.0, 2.0, np.pi]])
    log = scan_log(ROOM, poses, n_beams=720, fov=2 * np.pi)
    grid = rasterise_scans(log, RasterParams(resolution=0.1, margin=0.5))
    def state(x: float, y: float) -> int:
        r, c = grid.cell_of(np.array([x, y]))
        return int(grid.cells[r, c])

    assert state(3.0, 2.0) == FREE
    assert state(0.5, 3.5) == FREE
    # a wall on a cell boundary may fall in the cell on either side of it
    assert OCCUPIED in (state(-0.05, 2.0), state(0.05, 2.0))
    assert OCCUPIED in (state(3.0, 3.95), state(3.0, 4.05))
    assert state(-0.3, 2.0) == UNKNOWN
    # the free area is the room's 24 m², within a row of cells around the walls
    free_area = grid.free.sum() * grid.resolution**2
    assert free_area == pytest.approx(24.0, rel=0.08)


def test_moving_scans_skip_standstill() -> None:
    poses = np.array([[0, 0, 0], [0.01, 0, 0], [0.3, 0, 0], [0.3, 0, 0.5], [np.nan, 0, 0]])
    assert moving_scans(poses, 0.25, np.deg2rad(10)).tolist() == [0, 2, 3]


def test_far_returns_cut_to_free_space() -> None:
    log = scan_log(ROOM, np.array([[2.0, 2.0, 0.0]]), n_beams=8, fov=2 * np.pi)
    _, ends, hit = beams_of(log, 1.0)
    assert not hit.any()
    np.testing.assert_allclose(np.hypot(*(ends - [2.0, 2.0]).T), 1.0)


def test_bad_logs() -> None:
    log = scan_log(ROOM, np.array([[2.0, 2.0, 0.0]]), n_beams=8, fov=2 * np.pi)
    log.beam_ranges[:] = np.nan
    with pytest.raises(InputError, match="no laser returns"):
        rasterise_scans(log)
    log = scan_log(ROOM, np.array([[2.0, 2.0, 0.0]]), n_beams=8, fov=2 * np.pi)
    with pytest.raises(InputError, match="exceeds the limit"):
        rasterise_scans(log, RasterParams(resolution=0.001))
