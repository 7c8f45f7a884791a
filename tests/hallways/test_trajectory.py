"""Straight runs of a trajectory: resampling, Douglas-Peucker, joining pieces into corridors."""

from __future__ import annotations

import itertools

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from romap.hallways.trajectory import (
    TrajectoryParams,
    douglas_peucker,
    resample_path,
    straight_runs,
)


def polyline(*corners: tuple[float, float], step: float = 0.1) -> np.ndarray:
    """Points every ``step`` along the polyline through ``corners``."""
    pts = [np.asarray(corners[0], float)[None]]
    for p, q in itertools.pairwise(corners):
        a, b = np.asarray(p, float), np.asarray(q, float)
        n = max(int(np.ceil(np.hypot(*(b - a)) / step)), 1)
        pts.append(a + (b - a) * (np.arange(1, n + 1) / n)[:, None])
    return np.concatenate(pts)


def test_resample_spacing_and_standstill() -> None:
    path = np.array([[0.0, 0.0], [0.0, 0.0], [3.0, 0.0], [3.0, 0.0], [3.0, 4.0], [np.nan, 1.0]])
    out = resample_path(path, 0.5)
    steps = np.hypot(*np.diff(out, axis=0).T)
    np.testing.assert_allclose(steps, 0.5, atol=1e-9, rtol=0)  # 7 m of path, corner at 3 m
    assert len(out) == 15
    np.testing.assert_allclose(out[6], [3.0, 0.0])


def test_douglas_peucker_keeps_the_corner() -> None:
    path = polyline((0, 0), (10, 0), (10, 8))
    kept = douglas_peucker(path, 0.3)
    np.testing.assert_allclose(path[kept], [[0, 0], [10, 0], [10, 8]], atol=1e-9)


@settings(max_examples=30, deadline=None)
@given(st.lists(st.tuples(st.floats(-20, 20), st.floats(-20, 20)), min_size=2, max_size=40),
       st.floats(0.05, 2.0))
def test_douglas_peucker_pieces_within_tolerance(points, tolerance: float) -> None:
    path = np.array(points, float)
    kept = douglas_peucker(path, tolerance)
    assert kept[0] == 0
    assert kept[-1] == len(path) - 1
    for a, b in itertools.pairwise(kept):
        chord = path[b] - path[a]
        rel = path[a:b + 1] - path[a]
        norm = np.hypot(*chord)
        dist = (np.abs(rel[:, 0] * chord[1] - rel[:, 1] * chord[0]) / norm if norm > 1e-12
                else np.hypot(*rel.T))
        assert np.all(dist <= tolerance + 1e-9)


def test_l_shaped_path_gives_two_runs() -> None:
    runs = straight_runs(polyline((0, 0), (15, 0), (15, 12)))
    assert len(runs) == 2
    first, second = runs
    assert abs(first.axis @ [1.0, 0.0]) > np.cos(np.deg2rad(1))
    assert abs(second.axis @ [0.0, 1.0]) > np.cos(np.deg2rad(1))
    np.testing.assert_allclose([first.length, second.length], [15.0, 12.0], atol=0.6)


def test_corridor_driven_twice_is_one_run() -> None:
    # Out along y = 0.3, a U-turn, back along y = -0.3: one corridor.
    path = polyline((0, 0.3), (20, 0.3), (21, 0.0), (20, -0.3), (2, -0.3))
    runs = straight_runs(path)
    assert len(runs) == 1
    assert abs(runs[0].centre[1]) < 0.1
    np.testing.assert_allclose(runs[0].length, 20.0, atol=0.5)


def test_parallel_corridors_stay_apart() -> None:
    path = polyline((0, 0), (20, 0), (20, 5), (0, 5))
    runs = straight_runs(path)
    assert len(runs) == 2
    assert sorted(round(float(r.centre[1])) for r in runs) == [0, 5]


def test_pieces_with_a_detour_continue_the_corridor() -> None:
    # A swerve around an obstacle splits the straight line; both sides join again.
    path = polyline((0, 0), (8, 0), (9, 1.2), (10, 0), (20, 0))
    runs = straight_runs(path)
    assert len(runs) == 1
    np.testing.assert_allclose(runs[0].extent[1] - runs[0].extent[0], 20.0, atol=0.5)


def test_short_runs_dropped() -> None:
    assert straight_runs(polyline((0, 0), (5, 0))) == []
    assert len(straight_runs(polyline((0, 0), (5, 0)), TrajectoryParams(min_run_length=4))) == 1
    assert straight_runs(np.zeros((0, 2))) == []
    assert straight_runs(np.zeros((1, 2))) == []
