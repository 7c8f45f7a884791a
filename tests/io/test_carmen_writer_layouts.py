"""The CARMEN writer picks FLASER for every beam count whose old-format layout the readers infer
(180/181/360/361 beams, as the shared Radish logs), so an aligned log keeps its scanner."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from romap.io._carmen_messages import old_laser_geometry
from romap.io.carmen import read_carmen
from romap.io.carmen_writer import flaser_compatible, write_carmen
from romap.scan_log import ScanLog


def _log(beams: int, start: float, step: float) -> ScanLog:
    rng = np.random.default_rng(beams)
    n = 4
    angles = np.tile(start + step * np.arange(beams), (n, 1))
    ranges = rng.uniform(0.5, 20.0, size=(n, beams)).round(3)
    ranges[:, ::17] = np.nan
    poses = np.column_stack([np.arange(n) * 0.5, np.zeros(n), np.linspace(0, 0.3, n)])
    return ScanLog.from_rows(times=np.arange(n) + 100.0, laser_poses=poses, robot_poses=poses,
                             ranges=ranges, angles=angles, max_ranges=np.full(n, 50.0))


@pytest.mark.parametrize("beams", [180, 181, 360, 361])
def test_old_layouts_are_written_as_flaser_and_read_back(tmp_path: Path, beams: int) -> None:
    start, step = old_laser_geometry(beams)
    log = _log(beams, start, step)
    assert flaser_compatible(log)
    path = tmp_path / "a.log"
    assert write_carmen(log, path, host="romap-align") == "FLASER"
    back = read_carmen(path)
    np.testing.assert_allclose(back.padded()[1], log.padded()[1], atol=1e-9)
    np.testing.assert_allclose(back.padded()[0], log.padded()[0], atol=5e-4, equal_nan=True)
    np.testing.assert_allclose(back.laser_poses, log.laser_poses, atol=5e-7)
    assert " romap-align " in path.read_text()


def test_a_180_degree_360_beam_scan_ending_on_the_far_side_is_not_flaser() -> None:
    log = _log(360, -np.pi / 2, np.pi / 359)
    assert not flaser_compatible(log)
