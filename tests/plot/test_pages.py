"""Pictures of large maps are drawn on pages of bounded size."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from matplotlib.image import imread

from romap.cli import main
from romap.io.json_format import write_json_map
from romap.plot import plot_map
from romap.plot.pages import HALLWAYS_PER_PAGE, page_maps, page_path
from romap.segment_map import LEFT, NO_HALLWAY, RIGHT, SegmentMap


def _many_hallways(n: int) -> SegmentMap:
    """``n`` parallel 4 m hallways of two walls each, plus one segment in no hallway."""
    starts, ends, halls, sides = [], [], [], []
    for h in range(n):
        for side, y in ((LEFT, 1.0), (RIGHT, -1.0)):
            starts.append([0.0, 10.0 * h + y])
            ends.append([4.0, 10.0 * h + y])
            halls.append(h)
            sides.append(side)
    starts.append([0.0, -20.0])
    ends.append([1.0, -20.0])
    halls.append(NO_HALLWAY)
    sides.append(0)
    from romap.hallways.frames import assign_hallway_frames  # noqa: PLC0415

    seg_map = SegmentMap.from_arrays(starts, ends, hallways=halls, sides=sides,
                                     true_labels=[0] * len(halls))
    return assign_hallway_frames(seg_map)


def test_pages_hold_whole_hallways_and_every_segment() -> None:
    seg_map = _many_hallways(2 * HALLWAYS_PER_PAGE + 1)
    pages = page_maps(seg_map)
    assert [len(p.hallway_ids) for p in pages] == [HALLWAYS_PER_PAGE, HALLWAYS_PER_PAGE, 1]
    assert sum(len(p) for p in pages) == len(seg_map)
    assert np.sum(pages[0].hallways == NO_HALLWAY) == 1
    assert page_maps(_many_hallways(3))[0] is not None and len(page_maps(_many_hallways(3))) == 1


def test_a_large_map_is_drawn_on_bounded_pages(tmp_path: Path) -> None:
    small = plot_map(_many_hallways(HALLWAYS_PER_PAGE), tmp_path / "small.png")
    big = plot_map(_many_hallways(HALLWAYS_PER_PAGE + 2), tmp_path / "big.png")
    assert small == [tmp_path / "small.png"]
    assert big == [tmp_path / "big.png", tmp_path / "big.p2.png"]
    height_full = imread(tmp_path / "small.png").shape[0]
    assert imread(big[0]).shape[0] <= height_full * 1.05  # no page grows past a full page
    assert imread(big[1]).shape[0] < height_full
    assert page_path("m.svg", 3) == Path("m.p3.svg")


def test_romap_plot_names_every_page(tmp_path: Path, capsys) -> None:
    path = tmp_path / "m.json"
    write_json_map(_many_hallways(HALLWAYS_PER_PAGE + 1), path)
    assert main(["plot", str(path), "--out", str(tmp_path / "m.png")]) == 0
    assert capsys.readouterr().out == f"wrote {tmp_path / 'm.png'}, {tmp_path / 'm.p2.png'}\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["m.json", "m.p2.png", "m.png"]


def test_a_long_hallway_draws_without_matplotlib_notes(tmp_path: Path, caplog) -> None:
    n = 400
    xs = np.linspace(0.0, 1000.0, n + 1)[:-1]
    starts = [[x, 1.0] for x in xs] + [[x, -1.0] for x in xs]
    ends = [[x + 2.0, 1.0] for x in xs] + [[x + 2.0, -1.0] for x in xs]
    from romap.hallways.frames import assign_hallway_frames  # noqa: PLC0415

    seg_map = assign_hallway_frames(SegmentMap.from_arrays(
        starts, ends, hallways=[0] * (2 * n), sides=[LEFT] * n + [RIGHT] * n,
        true_labels=[0] * (2 * n)))
    with caplog.at_level("INFO"):
        plot_map(seg_map, tmp_path / "long.png")
    assert not [r for r in caplog.records if r.name.startswith("matplotlib")]
