"""Wall objects: exact moments, TLS line against an eigen-decomposition, O(1) updates."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from romap.model import LabelView, WallStats, build_instances
from romap.model.instance import segment_moments
from romap.model.walls import line_from_moments
from tests.model.factories import synthetic_map
from tests.model.tolerances import assert_features_close, rounding_tolerance


def test_moments_match_numerical_integration() -> None:
    rng = np.random.default_rng(0)
    a, b = rng.normal(size=(5, 2)), rng.normal(size=(5, 2))
    t = (np.arange(20000) + 0.5) / 20000
    for i in range(5):
        pts = a[i] + t[:, None] * (b[i] - a[i])
        length = np.hypot(*(b[i] - a[i]))
        want = length * np.array([1.0, *pts.mean(0), (pts[:, 0] ** 2).mean(),
                                  (pts[:, 0] * pts[:, 1]).mean(), (pts[:, 1] ** 2).mean()])
        np.testing.assert_allclose(segment_moments(a[i : i + 1], b[i : i + 1])[0], want,
                                   rtol=1e-7, atol=1e-9)


@settings(max_examples=60, deadline=None)
@given(st.integers(0, 2**32 - 1))
def test_line_is_smallest_eigenvector(seed: int) -> None:
    rng = np.random.default_rng(seed)
    n = int(rng.integers(1, 6))
    a = rng.normal(size=(n, 2)) * rng.uniform(0.1, 5)
    b = a + rng.normal(size=(n, 2))
    m = segment_moments(a, b).sum(0)
    out = rng.normal(size=2)
    nx, ny, c = line_from_moments(*m, *out)
    centroid = m[1:3] / m[0]
    cov = np.array([[m[3], m[4]], [m[4], m[5]]]) - m[0] * np.outer(centroid, centroid)
    vals, vecs = np.linalg.eigh(cov)
    assert np.hypot(nx, ny) == pytest.approx(1.0, abs=1e-12)
    assert nx * out[0] + ny * out[1] >= 0
    if vals[1] - vals[0] > 1e-9 * max(vals[1], 1e-300):
        assert abs(vecs[:, 0] @ [nx, ny]) == pytest.approx(1.0, abs=1e-9)
    assert c == pytest.approx(nx * centroid[0] + ny * centroid[1], abs=1e-12)


def test_single_segment_line_passes_through_it() -> None:
    a, b = np.array([[1.0, 2.0]]), np.array([[4.0, 6.0]])
    nx, ny, c = line_from_moments(*segment_moments(a, b)[0], 0.0, 1.0)
    for p in (a[0], b[0]):
        assert nx * p[0] + ny * p[1] - c == pytest.approx(0.0, abs=1e-12)


def test_isotropic_scatter_gives_defined_line() -> None:
    # a "plus" of two equal perpendicular segments: isotropic scatter, still a finite line
    a, b = np.array([[-1.0, 0.0], [0.0, -1.0]]), np.array([[1.0, 0.0], [0.0, 1.0]])
    line = line_from_moments(*segment_moments(a, b).sum(0), 0.0, 1.0)
    assert np.all(np.isfinite(line))


@settings(max_examples=25, deadline=None)
@given(st.integers(0, 2**32 - 1))
def test_incremental_stats_equal_full(seed: int) -> None:
    rng = np.random.default_rng(seed)
    inst = build_instances(synthetic_map(rng, int(rng.integers(1, 30))))[0]
    labels = rng.integers(0, 3, inst.n)
    walls = WallStats.from_labels(inst, labels)
    stats_magnitude = np.concatenate([[inst.n], np.abs(inst.moments).sum(axis=0)])
    for _ in range(40):
        k, new = int(rng.integers(inst.n)), int(rng.integers(3))
        walls = walls.changed(inst, k, int(labels[k]), new)
        labels[k] = new
        full = WallStats.from_labels(inst, labels)
        # rounding relative to the magnitude of every moment that entered the sums
        assert_features_close(walls.stats.ravel(), full.stats.ravel(),
                              np.tile(rounding_tolerance(64.0 * stats_magnitude), len(full.stats)),
                              what="Wall statistics")
        (l1, h1), (l2, h2) = walls.lines(inst), full.lines(inst)
        np.testing.assert_array_equal(h1, h2)
        for side in np.flatnonzero(h2):
            tol = 1e-9 + line_rounding_bound(full.stats[side], walls.stats[side] - full.stats[side])
            np.testing.assert_allclose(l1[side], l2[side], rtol=0, atol=tol)


def line_rounding_bound(stats: np.ndarray, stats_error: np.ndarray) -> float:
    """First-order bound on how far rounding ``stats_error`` in the sums can move the line.

    The direction is the major axis of the central scatter matrix; a perturbation ``e`` of the
    sums turns it by about ``|e| (1 + |centroid|) / gap`` (``gap`` the eigenvalue gap), and the
    offset moves by that angle times the centroid's distance. A side whose only Wall is a short
    segment far from the origin has a tiny gap, so O(1) updated sums (which keep the rounding
    of every earlier add and remove) can differ from a fresh sum by more than 1e-9 there.
    """
    length, sx, sy, sxx, sxy, syy = stats[1:]
    cx, cy = sx / length, sy / length
    cxx, cxy, cyy = sxx - sx * cx, sxy - sx * cy, syy - sy * cy
    gap = np.hypot(cxx - cyy, 2.0 * cxy)
    lever = 1.0 + np.hypot(cx, cy)
    return float(10.0 * np.abs(stats_error).max() * lever * lever / max(gap, 1e-300))


def test_side_without_walls_has_no_line() -> None:
    rng = np.random.default_rng(1)
    inst = build_instances(synthetic_map(rng, 10))[0]
    view = LabelView.create(inst, np.full(inst.n, 1))
    assert not view.has_wall.any()
    assert np.all(np.isfinite(view.lines))
    g = view.geometry(np.arange(inst.n))
    assert not g.has.any()
