"""Pictures: files written atomically by extension, panels per hallway, mistakes counted."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from matplotlib.collections import LineCollection, PathCollection

from romap.errors import InputError, RomapError
from romap.io.paper_format import parse_paper_map, read_paper_map
from romap.labels import Label
from romap.plot import map_figure, plot_map
from romap.plot.style import LABEL_STYLES

TEXT = """L0_0:  (0,0) -- (2,0) W
L0_1:  (2,0) -- (2.085,0) D
L0_2:  (0,0.2) -- (2.5,0.2) W
L0_3:  (1,0.19) -- (1.02,0.15) O
L1_0:  (0,1) -- (0,2) W
L1_1:  (0.2,1) -- (0.2,2) W
"""


def _predicted(seg_map, wrong: list[int]):  # type: ignore[no-untyped-def]
    seg_map = seg_map.copy()
    seg_map.labels = seg_map.true_labels.copy()
    seg_map.labels[wrong] = (seg_map.labels[wrong] + 1) % 3
    probs = np.full((len(seg_map), 3), 0.1)
    probs[np.arange(len(seg_map)), seg_map.labels] = 0.8
    seg_map.marginals = probs
    return seg_map


def test_truth_only_one_panel_per_hallway_in_its_frame() -> None:
    seg_map = parse_paper_map(TEXT, "t.map")
    fig = map_figure(seg_map)
    titles = [ax.get_title(loc="left") for ax in fig.axes]
    assert titles == ["hallway L0: true labels", "hallway L1: true labels"]
    # L1 runs along y in the map; in its own frame it is horizontal: u spans ~1 m, v ~0.2 m
    lines = np.concatenate([c.get_segments() for c in fig.axes[1].collections])
    du = np.ptp(lines[:, :, 0])
    dv = np.ptp(lines[:, :, 1])
    assert du == pytest.approx(10.0, abs=1e-6) and dv == pytest.approx(2.0, abs=1e-6)
    for ax in fig.axes:
        assert ax.get_aspect() == 1.0


def test_styles_follow_figure_one() -> None:
    fig = map_figure(parse_paper_map(TEXT, "t.map"))
    by_label = {c.get_label(): c for c in fig.axes[0].collections
                if isinstance(c, LineCollection)}
    wall, door, other = (by_label[LABEL_STYLES[int(v)].name] for v in Label)
    assert wall.get_linestyle()[0][1] is not None  # dashed
    assert door.get_linestyle()[0][1] is None  # solid
    assert door.get_linewidth()[0] > wall.get_linewidth()[0] > other.get_linewidth()[0]
    assert len(door.get_segments()) == 1 and len(wall.get_segments()) == 2


def test_prediction_rows_mark_and_count_mistakes() -> None:
    seg_map = _predicted(parse_paper_map(TEXT, "t.map"), wrong=[1, 3])
    fig = map_figure(seg_map, confidence_alpha=True)
    titles = [ax.get_title(loc="left") for ax in fig.axes]
    assert titles == ["hallway L0: true labels", "hallway L0: predicted labels, 2 mistakes of 4",
                      "hallway L1: true labels", "hallway L1: predicted labels, 0 mistakes of 2"]
    marks = [c for c in fig.axes[1].collections if isinstance(c, PathCollection)]
    assert len(marks) == 1 and len(marks[0].get_offsets()) == 2
    assert not [c for c in fig.axes[3].collections if isinstance(c, PathCollection)]
    alphas = np.concatenate([c.get_colors()[:, 3] for c in fig.axes[1].collections
                             if isinstance(c, LineCollection)])
    assert np.allclose(alphas, 0.25 + 0.75 * (0.8 - 1 / 3) / (2 / 3))
    assert [ax.get_title(loc="left") for ax in map_figure(seg_map, show_truth=False).axes] == [
        "hallway L0: predicted labels", "hallway L1: predicted labels"]


def test_long_hallways_give_wide_short_figures(segments_dir: Path) -> None:
    fig = map_figure(read_paper_map(segments_dir / "l.map"))
    width, height = fig.get_size_inches()
    assert 10 <= width <= 15.0 and height < width / 1.5


@pytest.mark.parametrize(("suffix", "magic"), [(".png", b"\x89PNG"), (".svg", b"<?xml")])
def test_files_by_extension(tmp_path: Path, suffix: str, magic: bytes) -> None:
    target = tmp_path / "sub" / f"m{suffix}"
    plot_map(_predicted(parse_paper_map(TEXT, "t.map"), wrong=[0]), target, title="T")
    assert target.read_bytes().startswith(magic)
    assert [p.name for p in target.parent.iterdir()] == [target.name]


def test_svg_is_deterministic(tmp_path: Path) -> None:
    seg_map = parse_paper_map(TEXT, "t.map")
    plot_map(seg_map, tmp_path / "a.svg")
    plot_map(seg_map, tmp_path / "b.svg")
    assert (tmp_path / "a.svg").read_bytes() == (tmp_path / "b.svg").read_bytes()


def test_unknown_picture_extension(tmp_path: Path) -> None:
    with pytest.raises(InputError) as info:
        plot_map(parse_paper_map(TEXT, "t.map"), tmp_path / "m.jpg")
    assert str(info.value) == (f"{tmp_path / 'm.jpg'}: unknown picture extension '.jpg', "
                               "expected one of .png, .svg, .pdf")
    assert not list(tmp_path.iterdir())


def test_segments_without_hallway_get_a_map_frame_panel() -> None:
    seg_map = parse_paper_map(TEXT, "t.map")
    seg_map.hallways[4:] = -1
    titles = [ax.get_title(loc="left") for ax in map_figure(seg_map).axes]
    assert titles[-1] == "no hallway (map frame): true labels"


def test_tall_panels_shrink_the_scale() -> None:
    # L0 is 10 m long; L1, drawn in L0's frame, is 1000 m deep: without a cap on panel height
    # the common scale of 0.4 in/m would make a 400-inch figure.
    seg_map = parse_paper_map("L0_0:  (0,0) -- (1,0) W\nL0_1:  (0,0.2) -- (1,0.2) W\n"
                              "L1_0:  (0,0) -- (0,100) O\n", "t.map")
    seg_map.frames[1] = seg_map.frames[0]
    fig = map_figure(seg_map)
    width, height = fig.get_size_inches()
    assert 8 < height < 12 and width >= 6


def test_options_the_map_cannot_honour() -> None:
    truth_only = parse_paper_map(TEXT, "t.map")
    with pytest.raises(RomapError) as info:
        map_figure(truth_only, show_truth=False)
    assert str(info.value) == ("the map has only true labels, and they are left out: nothing "
                               "to draw")
    with pytest.raises(RomapError) as info:
        map_figure(truth_only, confidence_alpha=True)
    assert str(info.value) == "confidence shading needs marginals, and the map has none"
    pred_only = _predicted(truth_only, wrong=[])
    pred_only.true_labels[:] = -1
    with pytest.raises(RomapError) as info:
        map_figure(pred_only, show_prediction=False)
    assert str(info.value) == ("the map has only predicted labels, and they are left out: "
                               "nothing to draw")
    # unlabelled maps still draw their geometry
    pred_only.labels[:] = -1
    assert [ax.get_title(loc="left") for ax in map_figure(pred_only, show_truth=False).axes] == [
        "hallway L0: unlabelled", "hallway L1: unlabelled"]
