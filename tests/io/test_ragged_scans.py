"""Ragged scan storage (issue 15, section 2): the shared logs read bit for bit as when scans were
padded, and every consumer gives on a log of mixed widths what it gives scan by scan."""

from __future__ import annotations

import hashlib
from pathlib import Path

import numpy as np
import pytest

from romap.grids.from_scans import beams_of
from romap.io.carmen import read_carmen
from romap.scan_log import ScanLog
from romap.scans.extract import extract_lines

#: sha256 (first 16 hex digits) of every scan's ranges and angles, then times, poses, maximum
#: ranges and odometry, recorded from the padded reader (main at a83d6df) before the change.
PADDED_READER_FINGERPRINTS = {
    "corrected/csail-corrected.log.gz": "d3b801b472f27c97",
    "corrected/freiburg-101-corrected.log.gz": "0321d7912f9d3f58",
    "corrected/intel-corrected.log.gz": "b7655110363e699d",
}


def fingerprint(log: ScanLog) -> str:
    digest = hashlib.sha256()
    for k in range(len(log)):
        digest.update(log.scan_ranges(k).tobytes())
        digest.update(log.scan_angles(k).tobytes())
    for array in (log.times, log.laser_poses, log.robot_poses, log.max_ranges, log.odometry):
        digest.update(np.ascontiguousarray(array).tobytes())
    return digest.hexdigest()[:16]


@pytest.mark.parametrize("name", sorted(PADDED_READER_FINGERPRINTS))
def test_shared_logs_read_bit_for_bit_as_before(logs_dir: Path, name: str) -> None:
    assert fingerprint(read_carmen(logs_dir / name)) == PADDED_READER_FINGERPRINTS[name]


def mixed_log() -> ScanLog:
    """Scans of 181, 361, 40 and 181 beams of a room 4 m x 6 m seen from inside."""
    rng = np.random.default_rng(3)
    ranges, angles, poses = [], [], []
    for k, n in enumerate((181, 361, 40, 181)):
        a = np.linspace(-np.pi / 2, np.pi / 2, n)
        x, y, th = 0.2 * k, 0.1 * k, 0.05 * k
        c, s = np.cos(th + a), np.sin(th + a)
        with np.errstate(divide="ignore"):
            r = np.minimum(np.where(c > 0, (2.0 - x) / c, np.inf), np.where(c < 0, (-2.0 - x) / c,
                           np.inf))
            r = np.minimum(r, np.where(s > 0, (3.0 - y) / s, np.where(s < 0, (-3.0 - y) / s,
                                                                       np.inf)))
        r = r + rng.normal(0, 0.005, n)
        r[rng.random(n) < 0.05] = np.nan
        ranges.append(r), angles.append(a), poses.append((x, y, th))
    return ScanLog.from_rows(times=np.arange(4.0), laser_poses=poses, robot_poses=poses,
                             ranges=ranges, angles=angles, max_ranges=np.full(4, 80.0))


def test_extraction_of_mixed_widths_equals_scan_by_scan() -> None:
    log = mixed_log()
    whole = extract_lines(log)
    assert len(whole) > 4 and set(whole.scans.tolist()) == {0, 1, 2, 3}
    for k in range(len(log)):
        alone = extract_lines(log.subset(np.array([k])))
        mine = whole.scans == k
        np.testing.assert_array_equal(whole.starts[mine], alone.starts)
        np.testing.assert_array_equal(whole.moments[mine], alone.moments)
        np.testing.assert_array_equal(whole.counts[mine], alone.counts)


def test_ray_casting_beams_of_mixed_widths_equal_scan_by_scan() -> None:
    log = mixed_log()
    origins, ends, hit = beams_of(log, 3.5)
    parts = [beams_of(log.subset(np.array([k])), 3.5) for k in range(len(log))]
    np.testing.assert_array_equal(origins, np.concatenate([p[0] for p in parts]))
    np.testing.assert_array_equal(ends, np.concatenate([p[1] for p in parts]))
    np.testing.assert_array_equal(hit, np.concatenate([p[2] for p in parts]))
    assert len(ends) == int(np.isfinite(log.beam_ranges).sum())
