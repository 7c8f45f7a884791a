"""World files romap writes are read back; worlds with nothing to draw or scan fail cleanly."""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from romap.cli import main
from romap.errors import InputError
from romap.segment_map import NO_HALLWAY
from romap.sim.generate import generate_world
from romap.sim.plot import plot_world
from romap.sim.world_io import read_world, write_world


def test_objects_in_no_hallway_round_trip(tmp_path: Path) -> None:
    world = generate_world("office", seed=1)
    walls = [replace(world.walls[0], hallway=NO_HALLWAY), *world.walls[1:]]
    doors = [replace(world.doors[0], hallway=NO_HALLWAY), *world.doors[1:]]
    path = tmp_path / "w.json"
    write_world(replace(world, walls=walls, doors=doors), path)
    doc = json.loads(path.read_text())
    assert doc["walls"][0]["hallway"] is None and doc["doors"][0]["hallway"] is None
    again = read_world(path)
    assert again.walls[0].hallway == NO_HALLWAY and again.doors[0].hallway == NO_HALLWAY


def test_a_world_without_surfaces_is_drawn(tmp_path: Path) -> None:
    world = replace(generate_world("office", seed=2), walls=[], doors=[], clutter=[])
    plot_world(world, tmp_path / "w.png")
    bare = replace(world, hallways=[], trajectory=np.zeros((0, 4)))
    plot_world(bare, tmp_path / "bare.svg")
    assert (tmp_path / "w.png").stat().st_size > 0 and (tmp_path / "bare.svg").is_file()


def test_a_world_without_trajectory_names_its_file(tmp_path: Path,
                                                   capsys: pytest.CaptureFixture) -> None:
    path = tmp_path / "w.json"
    write_world(replace(generate_world("office", seed=3), trajectory=np.zeros((0, 4))), path)
    assert main(["simulate", "--world", str(path), "--out", str(tmp_path / "o")]) == 1
    err = capsys.readouterr().err
    assert err == f"romap simulate: error: {path}: the world has no trajectory (need at least 2 " \
                  "poses) to take scans along\n"
    assert not (tmp_path / "o").exists()


def test_a_file_name_with_a_newline_stays_on_one_line() -> None:
    err = InputError("bad\nname.map", "malformed", 3)
    assert str(err) == "'bad\\nname.map':3: malformed"
