"""Fuzzing the ROS bag reader: damaged ROS 1 and ROS 2 bags raise InputError, nothing else."""

from __future__ import annotations

import shutil
import tempfile
from pathlib import Path

import pytest
from hypothesis import given
from hypothesis import strategies as st

pytest.importorskip("rosbags")

from romap.errors import InputError
from romap.io.rosbag import read_rosbag
from tests.fuzzing import fuzz
from tests.io.test_rosbag import make_bag

FUZZ = fuzz(0.25)
EDITS = st.lists(st.tuples(st.integers(0, 2**31), st.integers(0, 255)), min_size=1, max_size=6)


def _damage(path: Path, edits, cut) -> None:
    data = bytearray(path.read_bytes())
    for where, value in edits:
        data[where % len(data)] = value
    if cut is not None:
        data = data[: cut % len(data)]
    path.write_bytes(bytes(data))


def _check(path: Path) -> None:
    try:
        read_rosbag(path)
    except InputError as err:
        assert "\n" not in str(err)


@pytest.fixture(scope="module")
def bags(tmp_path_factory):
    root = tmp_path_factory.mktemp("bags")
    for name in "abc":
        (root / name).mkdir()
    return {"ros1": make_bag(root / "a", 1), "sqlite": make_bag(root / "b", 2),
            "mcap": make_bag(root / "c", 2, mcap=True)}


@FUZZ
@given(EDITS, st.one_of(st.none(), st.integers(0, 2**31)))
def test_damaged_ros1_bag(bags, edits, cut):
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "x.bag"
        shutil.copy(bags["ros1"], path)
        _damage(path, edits, cut)
        _check(path)


@FUZZ
@given(st.sampled_from(["sqlite", "mcap"]), st.booleans(), EDITS,
       st.one_of(st.none(), st.integers(0, 2**31)))
def test_damaged_ros2_bag(bags, storage, metadata, edits, cut):
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "bag"
        shutil.copytree(bags[storage], path)
        files = sorted(p for p in path.iterdir() if (p.name == "metadata.yaml") == metadata)
        _damage(files[0], edits, cut)
        _check(path)
