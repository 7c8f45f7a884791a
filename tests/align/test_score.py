"""The misalignment score: exact on a hand-made map, and it separates a drifted simulated log
from the clean one."""

from __future__ import annotations

import numpy as np

from romap.align.drift import DriftParams, drift_log
from romap.align.score import WARN_BELOW, misalignment_score, warning_line
from romap.pipeline import extract_map
from romap.scan_log import ScanLog
from romap.segment_map import SegmentMap
from tests.align.simulated import clean_log


def _one_wall_map() -> SegmentMap:
    return SegmentMap.from_arrays([[0.0, 1.0]], [[10.0, 1.0]])


def _log_with_returns_at(points: np.ndarray) -> ScanLog:
    """One scan at the origin, heading 0, with returns at ``points``."""
    r = np.hypot(points[:, 0], points[:, 1])
    a = np.arctan2(points[:, 1], points[:, 0])
    return ScanLog.from_rows(times=[0.0], laser_poses=[[0.0, 0.0, 0.0]],
                             robot_poses=[[0.0, 0.0, 0.0]], ranges=r[None, :],
                             angles=a[None, :], max_ranges=[30.0])


def test_the_score_counts_returns_within_the_distance_exactly() -> None:
    # Distances to the wall y = 1 (x in [0, 10]): 0, 0.04, 0.049, 0.051, 0.3, and a point past
    # the wall's end at 0.045 from the end point (within) and one at 0.06 (not).
    points = np.array([[2.0, 1.0], [3.0, 1.04], [4.0, 0.951], [5.0, 1.051], [6.0, 1.3],
                       [10.045, 1.0], [10.0, 1.06]])
    score = misalignment_score(_log_with_returns_at(points), _one_wall_map(), max_range=30.0)
    assert score == 4 / 7


def test_returns_beyond_the_range_do_not_count() -> None:
    points = np.array([[2.0, 1.0], [20.0, 5.0]])
    log = _log_with_returns_at(points)
    assert misalignment_score(log, _one_wall_map(), max_range=10.0) == 1.0
    assert misalignment_score(log, _one_wall_map(), max_range=30.0) == 0.5


def test_an_empty_map_scores_zero_and_no_returns_nan() -> None:
    log = _log_with_returns_at(np.array([[2.0, 1.0]]))
    assert misalignment_score(log, SegmentMap.from_arrays(np.zeros((0, 2)),
                                                          np.zeros((0, 2)))) == 0.0
    blind = ScanLog.from_rows(times=[0.0], laser_poses=[[0, 0, 0]], robot_poses=[[0, 0, 0]],
                              ranges=[[np.nan]], angles=[[0.0]], max_ranges=[30.0])
    assert np.isnan(misalignment_score(blind, _one_wall_map()))
    assert warning_line(float("nan"), "map") is None


def _score_with_drift(heading_bias_deg: float) -> float:
    drifted = drift_log(clean_log(), DriftParams(scale_error=0.05,
                                                 heading_bias=np.radians(heading_bias_deg),
                                                 seed=1))
    return misalignment_score(drifted, extract_map(drifted))


def test_the_score_separates_a_drifted_log_from_the_clean_one() -> None:
    clean = clean_log()
    good = misalignment_score(clean, extract_map(clean))
    drifted, worse = _score_with_drift(3.0), _score_with_drift(6.0)
    # The simulated path is open (no revisit): drift only bends walls, so the score falls
    # gradually; measured 0.98 clean, 0.66 at 3 degree/m, 0.58 at 6 degree/m.
    assert good >= 0.9 and good - drifted >= 0.2 and drifted > worse
    assert warning_line(good, "map") is None
    line = warning_line(worse, "map")
    assert worse < WARN_BELOW and line is not None
    assert line.startswith("warning:") and "--align" in line and "romap align" in line
