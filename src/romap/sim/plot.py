"""Pictures of a simulated world: labelled surfaces, the trajectory and a few scans.

Drawn with the same label styles as every romap map picture (:data:`romap.plot.LABEL_STYLES`:
walls dashed black, doors thick red, others thin green) by :func:`romap.plot.draw_segments`, and
saved by :func:`romap.plot.save_figure` (atomic PNG or SVG). Uses matplotlib's object API with no
pyplot, so no window opens and no global backend is switched. Scans and the trajectory are drawn
in blues and greys, never in the label colours. The figure is in the hallway's frame (axis
horizontal) so that a long hallway fills a wide, short picture.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from romap.plot import draw_segments, legend_handles, picture_format, save_figure
from romap.plot import style as S  # noqa: N812
from romap.scan_log import ScanLog
from romap.segment_map import HallwayFrame, SegmentMap
from romap.sim.world import World

#: Colours of the scans drawn (cycled) and of the trajectory: blues and greys, so that no scan
#: dot looks like a door (red) or an Other surface (green).
SCAN_COLOURS = ("#1f77b4", "#6baed6", "#08306b", "#4f6d8f")
TRAJECTORY_COLOUR = "#555555"
#: Width of the figure (inches) and the largest height.
FIGURE_WIDTH, MAX_FIGURE_HEIGHT = 14.0, 10.0


def _frame(world: World) -> HallwayFrame:
    if world.hallways:
        return world.hallways[0].frame
    return HallwayFrame((0.0, 0.0), (1.0, 0.0), 2.0)


def _draw(ax: Axes, frame: HallwayFrame, starts: np.ndarray, ends: np.ndarray,
          labels: np.ndarray) -> None:
    draw_segments(ax, frame.to_frame(starts), frame.to_frame(ends), np.asarray(labels))


def world_figure(world: World, log: ScanLog | None = None, *, n_scans: int = 4,
                 seg_map: SegmentMap | None = None, title: str | None = None,
                 crop: float | None = None) -> Figure:
    """A figure of the world (top) and, when ``seg_map`` is given, its labelled segments below.

    Args:
        world: the world; drawn in the frame of its first hallway.
        log: scans to draw ``n_scans`` of (evenly spread along the log), or None.
        n_scans: number of scans drawn (4).
        seg_map: extracted segments; predicted labels when it has any, else true labels, with
            mistakes circled like :func:`romap.plot.map_figure` does.
        title: title of the top panel; None describes the world.
        crop: metres beyond the hallway walls to show across the hallway; None shows all.
    """
    frame = _frame(world)
    surf = world.surfaces()
    rows = 1 if seg_map is None else 2
    uv = np.concatenate([frame.to_frame(surf.starts), frame.to_frame(surf.ends),
                         frame.to_frame(world.trajectory[:, 1:3].reshape(-1, 2))])
    if len(uv) == 0:  # nothing to draw but the frame: a box of the hallway's width
        uv = np.array([[-1.0, -frame.width / 2], [1.0, frame.width / 2]])
    lo, hi = uv.min(axis=0) - 0.5, uv.max(axis=0) + 0.5
    if crop is not None:  # the hallway band only: long hallways stay readable
        lo[1], hi[1] = max(lo[1], -frame.width / 2 - crop), min(hi[1], frame.width / 2 + crop)
    span = hi - lo
    # data panels at the width left after the axis labels, plus titles, ticks and the legend
    height = min(max((FIGURE_WIDTH - 0.9) * span[1] / span[0] * rows + 0.6 * rows + 0.5, 2.5),
                 MAX_FIGURE_HEIGHT)
    fig = Figure(figsize=(FIGURE_WIDTH, height), layout="constrained")
    axes = fig.subplots(rows, 1, squeeze=False, sharex=True)[:, 0]
    ax = axes[0]
    _draw(ax, frame, surf.starts, surf.ends, surf.labels)
    extra = []
    if len(world.trajectory):
        t = frame.to_frame(world.trajectory[:, 1:3])
        ax.plot(t[:, 0], t[:, 1], color=TRAJECTORY_COLOUR, lw=0.8, ls=(0, (1, 1.5)))
        extra.append(Line2D([], [], color=TRAJECTORY_COLOUR, lw=0.8, ls=(0, (1, 1.5)),
                            label="trajectory"))
    if log is not None and len(log) and n_scans > 0:
        picks = np.unique(np.linspace(0, len(log) - 1, n_scans).round().astype(int))
        for k, i in enumerate(picks):
            colour = SCAN_COLOURS[k % len(SCAN_COLOURS)]
            pts = frame.to_frame(log.points(int(i)))
            o = frame.to_frame(log.laser_poses[i, :2][None])[0]
            ax.plot(pts[:, 0], pts[:, 1], ".", ms=1.5, color=colour, alpha=0.7)
            ax.plot(o[0], o[1], "^", ms=5, color=colour)
        extra.append(Line2D([], [], ls="none", marker=".", color=SCAN_COLOURS[0],
                            label=f"{len(picks)} scans (triangle: laser)"))
    ax.set_title(title or f"world {world.name} (style {world.style})", loc="left", fontsize=9)
    mistakes = False
    if seg_map is not None:
        mistakes = _draw_segments_panel(axes[1], frame, seg_map)
    for a in axes:
        a.set_xlim(lo[0], hi[0])
        a.set_ylim(lo[1], hi[1])
        a.set_aspect("equal")
        a.set_ylabel("v (m)", fontsize=8)
        a.tick_params(labelsize=8)
    axes[-1].set_xlabel("u along the hallway (m)")
    fig.legend(handles=legend_handles(mistakes=mistakes) + extra, loc="outside upper right",
               ncol=6, frameon=False, fontsize=8)
    return fig


def _draw_segments_panel(ax: Axes, frame: HallwayFrame, seg_map: SegmentMap) -> bool:
    """Draw the extracted segments; True when mistakes could be marked (both label sets)."""
    predicted = bool(np.any(seg_map.labels >= 0))
    _draw(ax, frame, seg_map.starts, seg_map.ends,
          seg_map.labels if predicted else seg_map.true_labels)
    kind = "predicted" if predicted else "true"
    if not (predicted and np.any(seg_map.true_labels >= 0)):
        ax.set_title(f"extracted segments, {kind} labels", loc="left", fontsize=9)
        return False
    wrong = (seg_map.labels != seg_map.true_labels) & (seg_map.true_labels >= 0) & (
        seg_map.labels >= 0)
    if wrong.any():
        mids = frame.to_frame(seg_map.midpoints[wrong])
        ax.scatter(mids[:, 0], mids[:, 1], **S.MISTAKE_STYLE)  # type: ignore[arg-type]
    n = int(wrong.sum())
    circled = " (circled)" if n else ""
    ax.set_title(f"extracted segments, {kind} labels: {n} mistake{'s' * (n != 1)} of "
                 f"{len(seg_map)}{circled}", loc="left", fontsize=9)
    return True


def plot_world(world: World, path: str | Path, log: ScanLog | None = None,
               **kwargs: object) -> None:
    """Draw :func:`world_figure` to ``path`` (.png or .svg, checked before drawing)."""
    picture_format(path)
    save_figure(world_figure(world, log, **kwargs), path)  # type: ignore[arg-type]
