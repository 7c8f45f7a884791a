"""map_server YAML files: keys, defaults, paths relative to the YAML, one-line errors."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from romap.errors import InputError
from romap.grids import FREE, OCCUPIED
from romap.grids.map_server import read_map_server
from romap.grids.read import is_grid_path, read_grid
from tests.grids.images import room_picture, write_pgm, write_png

YAML = """image: {image}
resolution: 0.05
origin: [-1.5, 2.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
"""


def _map(tmp_path: Path, text: str = YAML, image: str = "map.pgm") -> Path:
    write_pgm(tmp_path / "map.pgm", room_picture())
    path = tmp_path / "map.yaml"
    path.write_text(text.format(image=image))
    return path


def test_reads_resolution_origin_and_image_relative_to_the_yaml(tmp_path: Path) -> None:
    grid = read_map_server(_map(tmp_path))
    assert grid.resolution == 0.05 and grid.origin == (-1.5, 2.0)
    assert grid.shape == room_picture().shape
    assert np.allclose(grid.centre_of(np.array([0, 0])), [-1.475, 2.025])
    absolute = _map(tmp_path, image=str(tmp_path / "map.pgm"))
    assert np.array_equal(read_map_server(absolute).cells, grid.cells)


def test_defaults_negate_and_mode(tmp_path: Path) -> None:
    minimal = _map(tmp_path, "image: {image}\nresolution: 0.1\n")
    grid = read_grid(minimal)
    assert grid.origin == (0.0, 0.0) and grid.resolution == 0.1
    negated = read_grid(_map(tmp_path, "image: {image}\nresolution: 0.1\nnegate: 1\n"))
    assert np.array_equal(negated.cells == FREE, grid.cells == OCCUPIED)
    write_png(tmp_path / "a.png", np.stack([room_picture()] * 3 + [
        np.full(room_picture().shape, 255, np.uint8)], axis=2))
    scale = _map(tmp_path, "image: {image}\nresolution: 0.1\nmode: scale\n", image="a.png")
    assert np.array_equal(read_grid(scale).cells, grid.cells)


@pytest.mark.parametrize(("text", "reason"), [
    ("image: nothere.pgm\nresolution: 0.05\n", "no such image file"),
    ("image: {image}\n", "missing key 'resolution'"),
    ("resolution: 0.05\n", "missing key 'image'"),
    ("image: {image}\nresolution: 0\n", "resolution must be a positive"),
    ("image: {image}\nresolution: -0.05\n", "resolution must be a positive"),
    ("image: {image}\nresolution: fine\n", "resolution must be a positive"),
    ("image: {image}\nresolution: 0.05\norigin: [0, 0, 0.5]\n", "rotated maps"),
    ("image: {image}\nresolution: 0.05\norigin: 3\n", "expected \\[x, y, yaw\\]"),
    ("image: {image}\nresolution: 0.05\nnegate: 2\n", "expected 0 or 1"),
    ("image: {image}\nresolution: 0.05\nfree_thresh: 0.7\n", "must be below"),
    ("image: {image}\nresolution: 0.05\noccupied_thresh: 1.5\n", "in \\[0, 1\\]"),
    ("image: {image}\nresolution: 0.05\nmode: fuzzy\n", "mode must be one of"),
    ("image: {image}\nresolution: [0.05\n", "not valid YAML"),
    ("- just\n- a list\n", "expected a YAML mapping"),
])
def test_bad_yaml_names_the_file(tmp_path: Path, text: str, reason: str) -> None:
    path = _map(tmp_path, text)
    with pytest.raises(InputError, match=reason) as info:
        read_grid(path)
    message = str(info.value)
    assert message.startswith(str(path)) and "\n" not in message


def test_read_grid_dispatch(tmp_path: Path) -> None:
    assert is_grid_path("a/map.YAML") and is_grid_path("f.pgm") and not is_grid_path("r.log")
    image = write_pgm(tmp_path / "floor.pgm", room_picture())
    assert read_grid(image, resolution=0.2).resolution == 0.2
    with pytest.raises(InputError, match="needs its scale: give --resolution"):
        read_grid(image)
    with pytest.raises(InputError, match="gives its own resolution"):
        read_grid(_map(tmp_path), resolution=0.05)


@pytest.mark.parametrize(("text", "reason"), [
    # found by the nightly fuzz run: 2,000 unclosed "{" kept PyYAML busy for more than 10 s
    ("image: map.pgm\nresolution: 0.05\nmode: " + "{" * 2000, "brackets nested more than 32"),
    ("image: map.pgm\nresolution: " + "[" * 600 + "]" * 600, "brackets nested more than 32"),
    # block nesting: PyYAML recursed past Python's stack (RecursionError)
    ("a:\n" + "".join(" " * i + "a:\n" for i in range(1, 1200)), "nested too deeply"),
    ("image: map.pgm\nresolution: 0.05\n#" + "x" * (1 << 20), "romap reads at most 1048576"),
])
def test_hostile_yaml_is_refused_in_one_line(tmp_path: Path, text: str, reason: str) -> None:
    path = _map(tmp_path)
    path.write_text(text)
    with pytest.raises(InputError, match=reason) as info:
        read_grid(path)
    assert str(info.value).startswith(str(path)) and "\n" not in str(info.value)
