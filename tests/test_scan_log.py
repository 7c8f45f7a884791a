"""ScanLog: ragged storage (each scan keeps its own beams), construction, views and points."""

from __future__ import annotations

import numpy as np
import pytest

from romap.scan_log import ScanLog


def _ragged() -> ScanLog:
    """Three scans of 2, 0 and 3 beams."""
    poses = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, np.pi / 2]]
    return ScanLog.from_rows(times=[0.0, 1.0, 2.0], laser_poses=poses, robot_poses=poses,
                             ranges=[[1.0, 2.0], [], [3.0, np.nan, 4.0]],
                             angles=[[0.0, 0.5], [], [-0.5, 0.0, 0.5]],
                             max_ranges=[80.0, 80.0, 80.0])


def test_empty_scan_log_can_be_built() -> None:
    log = ScanLog.from_rows(times=[], laser_poses=np.zeros((0, 3)), robot_poses=np.zeros((0, 3)),
                            ranges=np.zeros((0, 181)), angles=np.zeros((0, 181)), max_ranges=[])
    assert len(log) == 0 and log.offsets.tolist() == [0]
    assert log.beam_ranges.shape == (0,)
    assert log.all_points().shape == (0, 2)


def test_points_skip_no_returns() -> None:
    log = ScanLog.from_rows(times=[0.0], laser_poses=[[1.0, 2.0, np.pi / 2]],
                            robot_poses=[[1.0, 2.0, 0.0]], ranges=[[1.0, np.nan, 2.0]],
                            angles=[[0.0, 0.1, -np.pi / 2]], max_ranges=[80.0])
    np.testing.assert_allclose(log.points(0), [[1.0, 3.0], [3.0, 2.0]], atol=1e-12)
    np.testing.assert_allclose(log.all_points(), log.points(0))


def test_scans_are_stored_ragged_end_to_end() -> None:
    log = _ragged()
    assert log.offsets.tolist() == [0, 2, 2, 5] and log.widths.tolist() == [2, 0, 3]
    assert log.beam_ranges.shape == (5,)
    np.testing.assert_array_equal(log.scan_ranges(2), [3.0, np.nan, 4.0])
    assert log.scan_angles(1).shape == (0,)
    assert log.beam_scans().tolist() == [0, 0, 2, 2, 2]


def test_all_points_are_the_points_of_every_scan_in_order() -> None:
    log = _ragged()
    np.testing.assert_array_equal(log.all_points(),
                                  np.concatenate([log.points(k) for k in range(len(log))]))


def test_padded_rows_hold_each_scan_then_nan() -> None:
    ranges, angles = _ragged().padded()
    np.testing.assert_array_equal(ranges, [[1.0, 2.0, np.nan], [np.nan] * 3,
                                           [3.0, np.nan, 4.0]])
    np.testing.assert_array_equal(angles, [[0.0, 0.5, np.nan], [np.nan] * 3, [-0.5, 0.0, 0.5]])


@pytest.mark.parametrize("index", [slice(1, None), np.array([2, 0]), np.array([True, False, True])])
def test_subset_keeps_the_chosen_scans_beams(index: object) -> None:
    log = _ragged()
    part = log.subset(index)  # type: ignore[arg-type]
    kept = np.arange(len(log))[index]  # type: ignore[index]
    assert part.times.tolist() == log.times[kept].tolist()
    for k, j in enumerate(kept):
        np.testing.assert_array_equal(part.scan_ranges(k), log.scan_ranges(j))
        np.testing.assert_array_equal(part.scan_angles(k), log.scan_angles(j))


def test_offsets_must_match_the_scans() -> None:
    with pytest.raises(ValueError, match="offsets must rise from 0"):
        ScanLog(times=[0.0], laser_poses=[[0, 0, 0]], robot_poses=[[0, 0, 0]],
                beam_ranges=[1.0], beam_angles=[0.0], offsets=[0, 1, 2], max_ranges=[1.0])
    with pytest.raises(ValueError, match="same number of beams"):
        ScanLog.from_rows(times=[0.0], laser_poses=[[0, 0, 0]], robot_poses=[[0, 0, 0]],
                          ranges=[[1.0, 2.0]], angles=[[0.0]], max_ranges=[1.0])
