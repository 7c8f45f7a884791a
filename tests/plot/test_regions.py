"""One room or hall in its own picture."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from romap.labels import Label
from romap.plot import regions as region_plot
from romap.plot.regions import plot_region, region_figure, region_name
from romap.regions import find_regions
from tests.regions.world import corridor_and_room


def _labelled_room():
    grid, seg_map, path = corridor_and_room()
    m = find_regions(grid, seg_map, path).seg_map
    rid = next(r for r, reg in m.region_table.items() if reg.kind == "room")
    labels = np.full(len(m), int(Label.WALL), dtype=np.int8)
    truth = labels.copy()
    idx = np.flatnonzero(m.regions == rid)
    truth[idx[0]] = Label.DOOR  # one mistake in the room
    return replace(m, labels=labels, true_labels=truth), rid


def test_room_picture_has_truth_and_prediction_panels_at_the_fixed_scale() -> None:
    m, rid = _labelled_room()
    fig = region_figure(m, rid, doorways=[(1.0, 2.0)])
    axes = fig.get_axes()
    assert len(axes) == 2
    assert "1 mistake" in axes[1].get_title(loc="left")
    assert [c.get_gid() for c in axes[1].collections].count("mistakes") == 1
    assert "doorways" in [c.get_gid() for c in axes[0].collections]
    # fixed scale: panel width in inches / its x span in metres
    x0, x1 = axes[0].get_xlim()
    width_in = axes[0].get_position().width * fig.get_figwidth()
    assert width_in / (x1 - x0) == pytest.approx(0.4, rel=1e-6)
    y0, y1 = axes[0].get_ylim()
    height_in = axes[0].get_position().height * fig.get_figheight()
    assert height_in / (y1 - y0) == pytest.approx(0.4, rel=1e-6)
    name = region_name(m.region_table[rid])
    assert name == f"R{rid} room" and name in fig._suptitle.get_text()


def test_a_large_hall_is_drawn_bounded(monkeypatch) -> None:
    m, rid = _labelled_room()
    monkeypatch.setattr(region_plot, "REGION_MAX_SIDE", 1.0)
    fig = region_figure(m, rid)
    assert fig.get_figwidth() < 8.0
    assert "m per inch" in fig._suptitle.get_text()


def test_unlabelled_room_has_one_panel(tmp_path) -> None:
    m, rid = _labelled_room()
    m = replace(m, labels=np.full(len(m), -1, dtype=np.int8),
                true_labels=np.full(len(m), -1, dtype=np.int8))
    path = tmp_path / "room.png"
    plot_region(m, rid, path)
    assert path.stat().st_size > 1000
    assert len(region_figure(m, rid).get_axes()) == 1


def test_overview_marks_doorways_with_a_legend_entry() -> None:
    from romap.plot.overview import overview_figure  # noqa: PLC0415

    grid, seg_map, path = corridor_and_room()
    found = find_regions(grid, seg_map, path)
    centres = np.array([d.centre for d in found.doorways])
    fig = overview_figure(found.seg_map, doorways=centres)
    ax = fig.get_axes()[0]
    marks = [c for c in ax.collections if c.get_gid() == "doorways"]
    assert len(marks) == 1 and len(marks[0].get_offsets()) == len(centres) > 0
    labels = [t.get_text() for t in fig.legends[0].get_texts()]
    assert f"doorway between regions ({len(centres)})" in labels
    names = {t.get_text() for t in ax.texts}
    assert {"L0", next(f"R{r} room" for r, reg in found.seg_map.region_table.items()
                       if reg.kind == "room")} <= names
