"""Planar transform helpers behind the ROS bag reader: against homogeneous matrices."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from romap.io._planar_tf import FrameTree, compose, interpolate_poses

POSE = st.tuples(st.floats(-10, 10), st.floats(-10, 10), st.floats(-math.pi, math.pi))


def matrix(p):
    c, s = math.cos(p[2]), math.sin(p[2])
    return np.array([[c, -s, p[0]], [s, c, p[1]], [0, 0, 1]])


@settings(max_examples=50, deadline=None)
@given(POSE, POSE)
def test_compose_is_matrix_product(a, b):
    m = matrix(a) @ matrix(b)
    out = compose(np.array(a), np.array(b))[0]
    assert out[:2] == pytest.approx(m[:2, 2], abs=1e-9)
    assert math.cos(out[2]) == pytest.approx(m[0, 0], abs=1e-9)
    assert math.sin(out[2]) == pytest.approx(m[1, 0], abs=1e-9)


def test_interpolation_unwraps_heading():
    samples = np.array([[1.0, 0, 0, 3.0], [0.0, 2, 4, 0.0], [2.0, 0, 0, -3.0]])  # unsorted
    out = interpolate_poses(samples, np.array([0.5, 1.5]))
    assert out[0] == pytest.approx([1.0, 2.0, 1.5])
    assert out[1, 2] == pytest.approx(math.pi, abs=1e-9) or out[1, 2] == pytest.approx(-math.pi)


def test_frame_tree_lookup_and_errors():
    tree = FrameTree()
    tree.add("map", "odom", 0.0, (1.0, 0.0, 0.0), static=True)
    tree.add("odom", "base", 0.0, (0.0, 0.0, 0.0))
    tree.add("odom", "base", 2.0, (2.0, 0.0, math.pi / 2))
    tree.add("base", "laser", 0.0, (0.5, 0.0, 0.0), static=True)
    assert tree.chain("laser") == ["laser", "base", "odom", "map"]
    assert tree.has_dynamic(tree.chain("laser"))
    assert not tree.has_dynamic(["laser", "odom"])
    pose = tree.lookup("map", "laser", np.array([1.0]))[0]
    assert pose == pytest.approx([2.0 + 0.5 * math.cos(math.pi / 4), 0.5 * math.sin(math.pi / 4),
                                  math.pi / 4])
    assert tree.lookup("base", "laser", np.array([5.0]))[0] == pytest.approx([0.5, 0, 0])
    with pytest.raises(ValueError, match="two parents"):
        tree.add("map", "base", 0.0, (0, 0, 0))
    with pytest.raises(ValueError, match="own parent"):
        tree.add("x", "x", 0.0, (0, 0, 0))
    with pytest.raises(ValueError, match="not above"):
        tree.lookup("laser", "map", np.array([0.0]))
    tree.add("laser", "map", 0.0, (0, 0, 0))
    with pytest.raises(ValueError, match="cycle"):
        tree.chain("laser")
