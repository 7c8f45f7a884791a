"""A simulated log with drift added comes back to the simulator's truth; bad input fails with
one line."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from romap.align import align_log, geometry
from romap.align.drift import DriftParams, drift_log
from romap.align.evaluate import ate_rmse
from romap.align.loops import LoopClosure
from romap.errors import InputError, RomapError
from romap.scan_log import ScanLog
from tests.align.simulated import clean_log

pytest.importorskip("small_gicp")
pytest.importorskip("gtsam")
pytest.importorskip("evo")

#: Stated tolerance: ATE RMSE after the best rigid fit, metres (the issue's target on real logs).
TOLERANCE = 0.10


def test_a_drifted_simulated_log_returns_to_the_truth() -> None:
    truth = clean_log()
    # A stronger drift than the benchmark's: the simulated building is small.
    drifted = drift_log(truth, DriftParams(scale_error=0.05, heading_bias=np.radians(3.0), seed=1))
    assert ate_rmse(drifted.laser_poses, truth.laser_poses) > 0.5  # the drift is real
    result = align_log(drifted)
    assert ate_rmse(result.log.laser_poses, truth.laser_poses) <= TOLERANCE
    # Same scans and times, robot poses moved with the laser poses.
    np.testing.assert_array_equal(result.log.times, truth.times)
    np.testing.assert_array_equal(result.log.beam_ranges, truth.beam_ranges)
    np.testing.assert_array_equal(result.log.offsets, truth.offsets)
    assert ate_rmse(result.log.robot_poses, truth.robot_poses) <= TOLERANCE


def test_a_log_without_odometry_is_tracked_from_the_scans() -> None:
    truth = clean_log()
    still = replace(truth, laser_poses=np.zeros_like(truth.laser_poses),
                    robot_poses=np.zeros_like(truth.robot_poses))
    result = align_log(still)
    assert any("no odometry" in w for w in result.warnings)
    assert ate_rmse(result.log.laser_poses, truth.laser_poses) <= 3 * TOLERANCE


def _subset(count: int) -> ScanLog:
    log = clean_log()
    return log.subset(slice(0, count))


def test_one_scan_is_an_error() -> None:
    with pytest.raises(InputError, match="one scan"):
        align_log(_subset(1))


def test_no_scan_is_an_error() -> None:
    with pytest.raises(InputError, match="no laser scans"):
        align_log(_subset(0))


def test_only_max_range_readings_is_an_error() -> None:
    log = _subset(10)
    blind = replace(log, beam_ranges=np.full_like(log.beam_ranges, np.nan))
    with pytest.raises(InputError, match="only max-range readings"):
        align_log(blind)


def test_scans_that_do_not_overlap_make_registration_diverge() -> None:
    log = _subset(30)
    rng = np.random.default_rng(0)
    noise = replace(log, beam_ranges=rng.uniform(0.5, 20.0, size=log.beam_ranges.shape))
    with pytest.raises(RomapError, match="registration diverged"):
        align_log(noise)


def test_a_contradicting_loop_closure_is_rejected_and_named(monkeypatch) -> None:
    from romap.align import aligner  # noqa: PLC0415

    truth = clean_log()
    drifted = drift_log(truth, DriftParams(scale_error=0.05, heading_bias=np.radians(3.0), seed=1))
    real_find = aligner.find_loops
    first, last = 0, len(truth) - 1
    # A confident closure (sharp Hessian, high fitness) 2 m and 20 degrees away from the truth.
    wrong_pose = geometry.compose(geometry.relative(truth.laser_poses[first],
                                                    truth.laser_poses[last])[0],
                                  np.array([2.0, -1.0, np.radians(20.0)]))[0]
    wrong = LoopClosure(first, last, wrong_pose, 0.9, 0.01, True, np.eye(3) * 1e6)

    def with_a_wrong_closure(*args, **kwargs):
        found = real_find(*args, **kwargs)
        return found if kwargs.get("confirm") else [*found, wrong]

    monkeypatch.setattr(aligner, "find_loops", with_a_wrong_closure)
    result = align_log(drifted)
    assert any("rejected 1 loop closure(s) that contradict" in w and f"scans {first}-{last}" in w
               for w in result.warnings)
    assert ate_rmse(result.log.laser_poses, truth.laser_poses) <= TOLERANCE
