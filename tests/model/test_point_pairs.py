"""close_pairs finds exactly the pairs scipy's k-d tree finds (random, clustered, real maps)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial import cKDTree

from romap.io.paper_format import read_paper_map
from romap.model.instance import NEIGHBOUR_RADIUS
from romap.model.point_pairs import close_pairs


def kdtree_pairs(points: np.ndarray, radius: float) -> np.ndarray:
    raw = cKDTree(points).query_pairs(radius, output_type="ndarray").astype(np.int64)
    raw = np.sort(raw, axis=1)
    return raw[np.lexsort((raw[:, 1], raw[:, 0]))] if len(raw) else raw.reshape(0, 2)


def check(points: np.ndarray, radius: float) -> np.ndarray:
    got = close_pairs(points, radius)
    np.testing.assert_array_equal(got, kdtree_pairs(points, radius))
    return got


@pytest.mark.parametrize("seed", range(5))
def test_random_points(seed: int) -> None:
    rng = np.random.default_rng(seed)
    points = rng.uniform(-5.0, 5.0, (400, 2))
    assert len(check(points, NEIGHBOUR_RADIUS)) > 100  # a real test: many pairs found


def test_clusters_duplicates_and_grid_spacing() -> None:
    rng = np.random.default_rng(7)
    centres = rng.uniform(-20, 20, (30, 2))
    points = np.concatenate([centres + rng.normal(0, 0.2, (30, 2)) for _ in range(10)])
    points = np.concatenate([points, points[:50]])  # exact duplicates (shared endpoints)
    check(points, 0.4)
    grid = np.stack(np.meshgrid(np.arange(10) * 0.4, np.arange(10) * 0.4), -1).reshape(-1, 2)
    check(grid, 0.4)  # distances exactly at the radius, on cell borders
    check(grid - 0.2, 0.4)


def test_huge_coordinates_and_edge_cases() -> None:
    points = np.array([[1e9, -1e9], [1e9 + 0.1, -1e9], [-1e9, 1e9], [0.0, 0.0]])
    assert close_pairs(points, 0.4).tolist() == kdtree_pairs(points, 0.4).tolist() == [[0, 1]]
    assert close_pairs(points[:1], 0.4).shape == (0, 2)
    check(np.zeros((3, 2)), 0.0)  # radius 0: identical points only


@settings(max_examples=60, deadline=None)
@given(st.lists(st.tuples(st.integers(-30, 30), st.integers(-30, 30)), min_size=2, max_size=60),
       st.sampled_from([0.1, 0.25, 0.4, 1.0]))
def test_property_lattice_points(coords: list[tuple[int, int]], radius: float) -> None:
    """Points on a 0.1 m lattice: many distances fall exactly on the radius."""
    check(np.array(coords, dtype=float) * 0.1, radius)


def test_shared_maps(segments_dir: Path) -> None:
    for name in "alnu":
        seg_map = read_paper_map(segments_dir / f"{name}.map")
        assert len(check(np.concatenate([seg_map.starts, seg_map.ends]), NEIGHBOUR_RADIUS))
