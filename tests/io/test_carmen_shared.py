"""CARMEN reader on the eight shared Radish logs (skipped when ../shared is absent)."""

from __future__ import annotations

import gzip

import numpy as np
import pytest
from scipy.spatial import cKDTree

from romap.io.carmen import read_carmen

#: file -> (scans, beams, max range of the no-return rule), scans and beams from SOURCE.md.
LOGS = {
    "corrected/seattle-corrected.log.gz": (241, 361, 80.0),
    "corrected/aces-corrected.log.gz": (440, 180, 50.0),
    "corrected/intel-corrected.log.gz": (910, 180, 80.0),
    "corrected/csail-corrected.log.gz": (406, 361, 80.0),
    "corrected/freiburg-079-corrected.log.gz": (4791, 360, 80.0),
    "corrected/freiburg-101-corrected.log.gz": (292, 360, 80.0),
    "raw/csail-oldcarmen.log.gz": (1988, 361, 80.0),
    "raw/fr101.carmen.log.gz": (4758, 360, 80.0),
}


@pytest.mark.parametrize("name", sorted(LOGS))
def test_shared_log(logs_dir, name):
    scans, beams, max_range = LOGS[name]
    log = read_carmen(logs_dir / name)
    assert len(log) == scans
    assert log.padded()[0].shape == (scans, beams)
    assert np.all(log.max_ranges == max_range)
    valid = log.padded()[0][np.isfinite(log.padded()[0])]
    assert valid.min() > 0 and valid.max() < max_range
    assert 0.3 < valid.size / log.padded()[0].size <= 1.0  # most beams see something indoors
    assert np.isfinite(log.laser_poses).all() and np.isfinite(log.robot_poses).all()
    assert np.isfinite(log.padded()[1]).all()
    assert log.padded()[1][0, 0] == pytest.approx(-np.pi / 2)
    assert len(log.odometry) > 0
    if name.startswith("corrected/"):  # GMapping-corrected: laser pose == odometry pose
        assert np.array_equal(log.laser_poses, log.robot_poses)
        assert log.skipped.get("NEFF") == scans


def test_csail_raw_triplicates_are_read_once(logs_dir):
    """The old CARMEN logger wrote every csail scan as RAWLASER1, ROBOTLASER1 and FLASER."""
    log = read_carmen(logs_dir / "raw/csail-oldcarmen.log.gz")
    assert log.skipped["FLASER:duplicate"] == 1988
    assert log.skipped["RAWLASER1:duplicate"] == 1988
    assert len(np.unique(log.times)) == 1988
    assert np.all(np.diff(log.times) > 0)
    first = log.scan_angles(0)
    assert first[1] - first[0] == pytest.approx(0.008727)  # from the message


def _misalignment(log) -> float:
    """Mean over ~150 pairs of consecutive scans of the median distance (m) from the points of
    one scan to the nearest point of the next (pairs farther than 0.5 m ignored)."""
    medians = []
    for i in range(0, len(log) - 1, max(1, len(log) // 150)):
        a, b = log.points(i), log.points(i + 1)
        if min(len(a), len(b)) >= 10:
            d, _ = cKDTree(a).query(b, distance_upper_bound=0.5)
            medians.append(np.median(d[np.isfinite(d)]))
    return float(np.mean(medians))


@pytest.mark.parametrize("name", ["intel-corrected.log.gz", "freiburg-101-corrected.log.gz"])
def test_beam_rule_aligns_scans_best(logs_dir, name):
    """The GMapping-corrected poses fit CARMEN's beam rule better than the alternatives: a
    half-step shift either way, or 180/360 beams spread over 180 degrees with both ends."""
    log = read_carmen(logs_dir / "corrected" / name)
    n = int(log.widths[0])
    assert (log.widths == n).all()
    step = log.beam_angles[1] - log.beam_angles[0]
    carmen = _misalignment(log)
    rule = log.beam_angles.copy()
    for angles in (rule + step / 2, rule - step / 2,
                   np.tile(np.radians(-90 + np.arange(n) * 180 / (n - 1)), len(log))):
        log.beam_angles = angles
        assert carmen < _misalignment(log)


def test_rawlaser_poses_match_carmens_robotlaser(logs_dir, tmp_path):
    """csail raw without its ROBOTLASER1/FLASER copies: poses interpolated from ODOM agree
    with the poses CARMEN's robot module wrote into ROBOTLASER1 (RAWLASER1[i] = scan i+1).
    The last RAWLASER1 comes after the last ODOM: it has no pose and is skipped."""
    source = logs_dir / "raw/csail-oldcarmen.log.gz"
    with gzip.open(source, "rt") as handle:
        kept = [line for line in handle if not line.startswith(("ROBOTLASER1", "FLASER"))]
    (tmp_path / "raw.log").write_text("".join(kept))
    raw = read_carmen(tmp_path / "raw.log")
    ref = read_carmen(source)
    assert raw.skipped["RAWLASER1:outside-odometry"] == 1
    assert raw.times == pytest.approx(ref.times[1:], abs=1e-6)
    np.testing.assert_array_equal(raw.beam_ranges, ref.subset(slice(1, None)).beam_ranges)
    diff = raw.laser_poses - ref.laser_poses[1:]
    assert np.hypot(diff[:, 0], diff[:, 1]).max() < 1e-3
    heading = np.abs((diff[:, 2] + np.pi) % (2 * np.pi) - np.pi)
    # CARMEN's robot module interpolates the heading with the fraction reversed (it calls
    # carmen_robot_interpolate_heading(high, low, f)), romap linearly: they differ in turns.
    assert np.median(heading) < 0.01


def test_flaser_first_pose_is_the_laser(logs_dir):
    """fr101 raw logs ``PARAM robot_frontlaser_offset -0.04``: FLASER's first pose is 4 cm
    behind its second (odometry) pose along the heading, so the first is the laser's."""
    log = read_carmen(logs_dir / "raw/fr101.carmen.log.gz")
    th = log.robot_poses[:, 2]
    forward = np.cos(th) * (log.laser_poses[:, 0] - log.robot_poses[:, 0]) + np.sin(th) * (
        log.laser_poses[:, 1] - log.robot_poses[:, 1])
    assert forward == pytest.approx(np.full(len(log), -0.04), abs=1e-5)
    assert np.array_equal(log.laser_poses[:, 2], th)
