"""TUM trajectory files: yaw from quaternions, round trip, line-numbered errors."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from romap.errors import InputError
from romap.io.trajectory import parse_tum, quaternion_yaw, read_tum, write_tum


def rotation_matrix(qx, qy, qz, qw):
    """Reference: rotation matrix of a unit quaternion (x, y, z, w)."""
    return np.array([
        [1 - 2 * (qy * qy + qz * qz), 2 * (qx * qy - qz * qw), 2 * (qx * qz + qy * qw)],
        [2 * (qx * qy + qz * qw), 1 - 2 * (qx * qx + qz * qz), 2 * (qy * qz - qx * qw)],
        [2 * (qx * qz - qy * qw), 2 * (qy * qz + qx * qw), 1 - 2 * (qx * qx + qy * qy)],
    ])


@settings(max_examples=50, deadline=None)
@given(st.lists(st.floats(-1, 1), min_size=4, max_size=4).filter(
    lambda q: math.hypot(*q) > 0.1))
def test_yaw_is_heading_of_rotated_x_axis(q):
    q = np.array(q) / math.hypot(*q)
    x_axis = rotation_matrix(*q)[:, 0]
    assume(math.hypot(x_axis[0], x_axis[1]) > 0.01)  # heading undefined when x points up
    assert quaternion_yaw(*q) == pytest.approx(math.atan2(x_axis[1], x_axis[0]), abs=1e-9)


def test_parse_and_sort(tmp_path):
    s, c = math.sin(0.3), math.cos(0.3)
    text = f"# header\n2.0 1 2 0 0 0 {s} {c}\n\n1.0,3,4,5,0,0,0,1\n1.5\t0 0 0 0 0 1 0\n"
    poses = parse_tum(text)
    assert poses[:, 0].tolist() == [1.0, 1.5, 2.0]
    assert poses[:, 1:3].tolist() == [[3, 4], [0, 0], [1, 2]]
    assert poses[:, 3] == pytest.approx([0.0, math.pi, 0.6])


def test_round_trip(tmp_path):
    poses = np.array([[0.0, 1.0, -2.0, 0.1], [0.5, 1.5, -2.5, -3.0], [1.0, 0.0, 0.0, 3.1]])
    write_tum(tmp_path / "t.tum", poses)
    assert read_tum(tmp_path / "t.tum") == pytest.approx(poses, abs=1e-12)


@pytest.mark.parametrize(("text", "message"), [
    ("1 2 3\n", r"x.tum:1: expected 8 fields 't x y z qx qy qz qw', got 3"),
    ("# c\n1 2 3 4 a 0 0 1\n", r"x.tum:2: field 'qx' is not a number 'a'"),
    ("1 2 nan 4 0 0 0 1\n", r"x.tum:1: field 'y' is not finite"),
    ("1 2 3 4 0 0 0 0\n", r"x.tum:1: quaternion qx qy qz qw is zero"),
    ("# nothing\n", r"x.tum: no pose in the trajectory file"),
])
def test_errors(tmp_path, text, message):
    (tmp_path / "x.tum").write_text(text)
    with pytest.raises(InputError, match=message):
        read_tum(tmp_path / "x.tum")


def test_missing_file(tmp_path):
    with pytest.raises(InputError, match="no such file"):
        read_tum(tmp_path / "nope.tum")


@settings(max_examples=80, deadline=None)
@given(st.lists(st.one_of(
    st.text(alphabet="0123456789.-+eE naif,#\t", max_size=60),
    st.lists(st.sampled_from(["1", "-2.5", "nan", "inf", "x", "0", "1e999", ""]),
             min_size=6, max_size=10).map(" ".join)), max_size=6))
def test_fuzz_only_input_errors(lines):
    try:
        poses = parse_tum("\n".join(lines), "f.tum")
    except InputError as err:
        assert str(err).startswith("f.tum")
    else:
        assert poses.shape[1] == 4 and np.isfinite(poses).all()
