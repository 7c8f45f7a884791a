"""Pictures of simulated worlds use romap.plot's styles and saving, and never touch pyplot."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from matplotlib.collections import LineCollection
from matplotlib.colors import to_hex

from romap.errors import InputError
from romap.labels import Label
from romap.plot import LABEL_STYLES
from romap.sim import Scanner, generate_world, simulate_scans
from romap.sim.plot import SCAN_COLOURS, plot_world, world_figure


@pytest.fixture(scope="module")
def small() -> tuple:
    world = generate_world("office", seed=1, hallway_length=(8.0, 8.0))
    return world, simulate_scans(world, Scanner(scan_spacing=1.0), seed=1).log


def test_importing_and_drawing_keeps_the_backend_and_pyplot_untouched(tmp_path: Path) -> None:
    code = ("import sys, matplotlib; matplotlib.use('svg'); "
            "from romap.sim import generate_world; from romap.sim.plot import plot_world; "
            f"plot_world(generate_world('lab', seed=0, hallway_length=(6.0, 6.0)), "
            f"{str(tmp_path / 'w.png')!r}); "
            "print(matplotlib.get_backend(), 'matplotlib.pyplot' in sys.modules)")
    env = {**os.environ, "PYTHONPATH": str(Path(__file__).parents[2] / "src")}
    env.pop("MPLBACKEND", None)
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True, env=env)
    assert out.stdout.split() == ["svg", "False"]
    assert (tmp_path / "w.png").read_bytes()[:4] == b"\x89PNG"


def test_surfaces_are_drawn_in_the_label_styles_and_scans_in_neutral_colours(small: tuple,
                                                                             ) -> None:
    world, log = small
    fig = world_figure(world, log, n_scans=8)
    ax = fig.axes[0]
    by_label = {c.get_label(): c for c in ax.collections if isinstance(c, LineCollection)}
    for value in (Label.WALL, Label.DOOR, Label.OTHER):
        style = LABEL_STYLES[int(value)]
        coll = by_label[style.name]
        assert to_hex(coll.get_colors()[0]) == to_hex(style.color)
        assert coll.get_linewidths()[0] == style.linewidth
    _offset, dashes = by_label["Wall"].get_linestyle()[0]
    assert dashes is not None and len(dashes) == 2, "walls are dashed as in romap.plot"
    label_colours = {to_hex(s.color) for s in LABEL_STYLES.values()}
    line_colours = {to_hex(line.get_color()) for line in ax.lines}
    assert line_colours and not line_colours & label_colours
    assert {to_hex(c) for c in SCAN_COLOURS} <= line_colours


def test_mistakes_are_circled_with_the_map_marker(small: tuple) -> None:
    from romap.segment_map import SegmentMap  # noqa: PLC0415

    world, log = small
    seg = SegmentMap.from_arrays(np.array([[0.0, 1.0], [2.0, 1.0]]),
                                 np.array([[1.0, 1.0], [3.0, 1.0]]))
    seg.true_labels[:] = [Label.WALL, Label.DOOR]
    seg.labels[:] = [Label.WALL, Label.WALL]
    fig = world_figure(world, log, seg_map=seg)
    assert "1 mistake of 2" in fig.axes[1].get_title(loc="left")
    assert len(fig.axes[1].collections[-1].get_offsets()) == 1


def test_bad_picture_extension_is_an_input_error_before_drawing(small: tuple,
                                                                 tmp_path: Path) -> None:
    world, log = small
    with pytest.raises(InputError, match=r"unknown picture extension '\.jpg'"):
        plot_world(world, tmp_path / "w.jpg", log)
    assert not list(tmp_path.iterdir())
    plot_world(world, tmp_path / "w.svg", log)
    assert "<svg" in (tmp_path / "w.svg").read_text()[:400]
