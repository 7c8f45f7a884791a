"""Fuzzing the ROS bag reader: damaged ROS 1 and ROS 2 bags raise InputError, nothing else."""

from __future__ import annotations

import shutil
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


def _damaged(data: bytes, edits, cut) -> bytes:
    data = bytearray(data)
    for where, value in edits:
        data[where % len(data)] = value
    return bytes(data if cut is None else data[: cut % len(data)])


def _check(path: Path) -> None:
    try:
        read_rosbag(path)
    except InputError as err:
        assert "\n" not in str(err)


@pytest.fixture(scope="module")
def bags(tmp_path_factory):
    """Valid bags and one reused copy of each, which every example overwrites."""
    root = tmp_path_factory.mktemp("bags")
    for name in "abc":
        (root / name).mkdir()
    made = {"ros1": make_bag(root / "a", 1), "sqlite": make_bag(root / "b", 2),
            "mcap": make_bag(root / "c", 2, mcap=True)}
    copies = {}
    for kind, path in made.items():
        copies[kind] = root / f"fuzz-{kind}{path.suffix}"
        (shutil.copytree if path.is_dir() else shutil.copy)(path, copies[kind])
    return made, copies


@FUZZ
@given(EDITS, st.one_of(st.none(), st.integers(0, 2**31)))
def test_damaged_ros1_bag(bags, edits, cut):
    made, copies = bags
    copies["ros1"].write_bytes(_damaged(made["ros1"].read_bytes(), edits, cut))
    _check(copies["ros1"])


@FUZZ
@given(st.sampled_from(["sqlite", "mcap"]), st.booleans(), EDITS,
       st.one_of(st.none(), st.integers(0, 2**31)))
def test_damaged_ros2_bag(bags, storage, metadata, edits, cut):
    made, copies = bags
    folder = copies[storage]
    files = sorted(p.name for p in made[storage].iterdir())
    for name in files:  # restore every file, then damage one
        (folder / name).write_bytes((made[storage] / name).read_bytes())
    name = next(n for n in files if (n == "metadata.yaml") == metadata)
    (folder / name).write_bytes(_damaged((made[storage] / name).read_bytes(), edits, cut))
    _check(folder)
