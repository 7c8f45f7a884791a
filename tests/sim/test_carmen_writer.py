"""Simulated logs written as CARMEN: the layout of the real logs, and read back by read_carmen."""

from __future__ import annotations

import gzip
from pathlib import Path

import numpy as np
import pytest

from romap.errors import RomapError
from romap.io.carmen import read_carmen
from romap.sim import (
    Scanner,
    SimulatedLog,
    format_carmen,
    generate_world,
    simulate_scans,
    write_carmen,
)


def _sim(scanner: Scanner) -> SimulatedLog:
    world = generate_world("office", seed=2, hallway_length=(12.0, 12.0))
    return simulate_scans(world, scanner, seed=2)


def test_flaser_layout_matches_the_real_logs(tmp_path: Path) -> None:
    sim = _sim(Scanner(beams=361, scan_spacing=1.0))
    path = tmp_path / "sim.log.gz"
    assert write_carmen(sim.log, path) == "FLASER"
    lines = gzip.decompress(path.read_bytes()).decode().splitlines()
    flaser = [ln.split() for ln in lines if ln.startswith("FLASER ")]
    odom = [ln.split() for ln in lines if ln.startswith("ODOM ")]
    assert len(flaser) == len(odom) == len(sim.log)
    for k, tokens in enumerate(flaser):
        assert int(tokens[1]) == 361 and len(tokens) == 372  # as seattle-corrected.log.gz
        ranges = np.array(tokens[2:363], float)
        expected = np.where(np.isnan(sim.log.scan_ranges(k)), 81.92, sim.log.scan_ranges(k))
        np.testing.assert_allclose(ranges, expected, atol=5e-4)
        np.testing.assert_allclose(np.array(tokens[363:366], float), sim.log.laser_poses[k],
                                   atol=5e-7)
        assert tokens[-2] == "romap-sim" and float(tokens[-1]) == float(tokens[-3])
    assert all(len(t) == 10 for t in odom)


def test_other_scanners_are_written_as_robotlaser1() -> None:
    sim = _sim(Scanner(beams=271, fov_deg=270, max_range=30.0, scan_spacing=2.0))
    text = format_carmen(sim.log)
    rows = [ln.split() for ln in text.splitlines() if ln.startswith("ROBOTLASER1 ")]
    assert len(rows) == len(sim.log)
    t = rows[0]
    assert float(t[2]) == pytest.approx(-np.deg2rad(135), abs=1e-6)
    assert float(t[3]) == pytest.approx(np.deg2rad(270), abs=1e-6)
    assert float(t[4]) == pytest.approx(np.deg2rad(1), abs=1e-6)
    assert float(t[5]) == 30.0 and int(t[8]) == 271 and len(t) == 9 + 271 + 1 + 6 + 5 + 3
    with pytest.raises(RomapError, match="FLASER needs 181 or 361 beams"):
        format_carmen(sim.log, message="FLASER")


@pytest.mark.parametrize(("beams", "fov"), [(181, 180.0), (361, 180.0), (271, 270.0),
                                            (360, 360.0)])
def test_read_carmen_reads_what_we_write(tmp_path: Path, beams: int, fov: float) -> None:
    sim = _sim(Scanner(beams=beams, fov_deg=fov, max_range=50.0, scan_spacing=1.0))
    path = tmp_path / "sim.log"
    write_carmen(sim.log, path)
    log = read_carmen(path)
    assert len(log) == len(sim.log)
    np.testing.assert_allclose(log.laser_poses, sim.log.laser_poses, atol=5e-7)
    np.testing.assert_allclose(log.times, sim.log.times, atol=5e-7)
    np.testing.assert_allclose(log.padded()[1], sim.log.padded()[1], atol=1e-6)
    np.testing.assert_array_equal(np.isnan(log.padded()[0]), np.isnan(sim.log.padded()[0]))
    np.testing.assert_allclose(log.padded()[0], sim.log.padded()[0], atol=5e-4)
