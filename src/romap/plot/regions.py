"""One room or hall in its own picture: its segments by label, its outline, wall lines and doors.

Hallways have their own pictures along their axis (:mod:`romap.plot.hallways`, long ones split
into rows). A room or hall is drawn in map x/y at the same fixed scale
(``style.INCHES_PER_METRE``) so rooms compare at a glance; a hall too big for
``REGION_MAX_SIDE`` inches is drawn smaller (the scale is in the title), so no picture grows
without bound. With both true and predicted labels the picture has two panels side by side, and
the prediction panel circles every mistake. The region's outline is dashed in its kind's colour
(as in the overview), its wall lines dotted grey, doorways out of it marked.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from romap.plot import style as S  # noqa: N812
from romap.plot.hallways import draw_endpoints, draw_segments, legend_handles
from romap.plot.overview import DOORWAY_COLOUR, REGION_COLOURS
from romap.plot.save import picture_format, save_figure
from romap.segment_map import Region, SegmentMap

#: Longest side of one region panel (inches): bounds the picture of a large hall.
REGION_MAX_SIDE = 9.0
WALL_LINE_COLOUR = "0.55"
#: Narrowest picture (inches): room for the title and a three-column legend.
MIN_WIDTH = 6.5


def region_name(region: Region) -> str:
    """``R3 room`` / ``R7 hall`` / ``L0`` (hallways by hallway index), as in the overview."""
    if region.kind == "hallway" and region.hallway >= 0:
        return f"L{region.hallway}"
    return f"R{region.id} {region.kind}"


def _limits(seg_map: SegmentMap, idx: np.ndarray, region: Region) -> tuple[np.ndarray, ...]:
    pts = [seg_map.starts[idx], seg_map.ends[idx], np.asarray(region.outline).reshape(-1, 2)]
    both = np.vstack(pts) if sum(len(p) for p in pts) else np.zeros((1, 2))
    pad = S.PANEL_PADDING
    return both.min(axis=0) - pad, both.max(axis=0) + pad


def _draw(ax: Axes, seg_map: SegmentMap, idx: np.ndarray, region: Region, *,
          labels: np.ndarray, mistakes: np.ndarray | None,
          doorways: Sequence[tuple[float, float]], limits: tuple[np.ndarray, np.ndarray],
          title: str) -> None:
    colour = REGION_COLOURS.get(region.kind, "tab:gray")
    outline = np.asarray(region.outline, dtype=float).reshape(-1, 2)
    if len(outline) >= 3:
        ring = np.vstack([outline, outline[:1]])
        ax.plot(ring[:, 0], ring[:, 1], "--", color=colour, lw=0.8, zorder=1)
    for (x0, y0), (x1, y1) in region.wall_lines:
        ax.plot([x0, x1], [y0, y1], ":", color=WALL_LINE_COLOUR, lw=1.0, zorder=1)
    starts, ends = seg_map.starts[idx], seg_map.ends[idx]
    draw_segments(ax, starts, ends, labels)
    draw_endpoints(ax, starts, ends, labels)
    if mistakes is not None and mistakes.any():
        mids = 0.5 * (starts + ends)[mistakes]
        ax.scatter(mids[:, 0], mids[:, 1], gid="mistakes", **S.MISTAKE_STYLE)  # type: ignore[arg-type]
    if len(doorways):
        xy = np.asarray(doorways, dtype=float).reshape(-1, 2)
        ax.scatter(xy[:, 0], xy[:, 1], marker="D", s=30, color=DOORWAY_COLOUR, zorder=6,
                   gid="doorways")
    lo, hi = limits
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1], hi[1])
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)", fontsize=8, labelpad=1)
    ax.set_ylabel("y (m)", fontsize=8)
    ax.tick_params(labelsize=7)
    ax.set_title(title, loc="left", fontsize=9, pad=3)
    ax.grid(True, color="#e0e0e0", linewidth=0.5, zorder=0)
    ax.set_axisbelow(True)


def region_figure(seg_map: SegmentMap, region_id: int, *,
                  doorways: Sequence[tuple[float, float]] = (), title: str = "") -> Figure:
    """The picture of region ``region_id`` of ``seg_map`` (see the module docstring);
    ``doorways`` are the centres of its doorways (m)."""
    region = seg_map.region_table[region_id]
    idx = np.flatnonzero(seg_map.regions == region_id) if seg_map.regions is not None \
        else np.zeros(0, dtype=np.int64)
    lo, hi = _limits(seg_map, idx, region)
    span = hi - lo
    scale = min(S.INCHES_PER_METRE, REGION_MAX_SIDE / float(span.max()))
    panels = []
    truth, pred = seg_map.true_labels[idx], seg_map.labels[idx]
    if np.any(truth >= 0):
        panels.append(("true labels", truth, None))
    if np.any(pred >= 0) or not panels:
        mistakes = (pred >= 0) & (truth >= 0) & (pred != truth) if panels else None
        head = "predicted labels" if np.any(pred >= 0) else "unlabelled"
        if mistakes is not None:
            head += f", {int(mistakes.sum())} mistake{'s' * (int(mistakes.sum()) != 1)}"
        panels.append((head, pred, mistakes))
    margin_l, gap = S.LEFT_MARGIN, 0.6
    # panels share the figure's minimum width (the title and legend need it) rather than
    # leaving it empty beside them
    fill = (MIN_WIDTH - margin_l - S.RIGHT_MARGIN - (len(panels) - 1) * gap) / len(panels)
    panel_w = max(scale * span[0], 2.5, fill)
    panel_h = max(scale * span[1], 1.5)
    # a panel widened to its minimum shows more of the map around the region, same scale
    centre, half = 0.5 * (lo + hi), 0.5 * np.array([panel_w, panel_h]) / scale
    lo, hi = centre - half, centre + half
    width = margin_l + len(panels) * panel_w + (len(panels) - 1) * gap + S.RIGHT_MARGIN
    height = S.HEADER_HEIGHT + 0.3 + panel_h + S.PANEL_OVERHEAD
    width = max(width, MIN_WIDTH)
    fig = Figure(figsize=(width, height))
    for k, (head, labels, mistakes) in enumerate(panels):
        left = margin_l + k * (panel_w + gap)
        ax = fig.add_axes((left / width, (S.PANEL_OVERHEAD - 0.3) / height, panel_w / width,
                           panel_h / height))
        _draw(ax, seg_map, idx, region, labels=labels, mistakes=mistakes, doorways=doorways,
              limits=(lo, hi), title=f"{head} ({len(idx)} segments)")
    name = Path(seg_map.source).name if seg_map.source else ""
    default = (f"{name + ': ' if name else ''}{region_name(region)}, "
               f"{len(region.wall_lines)} wall lines, {1 / scale:.1f} m per inch")
    fig.suptitle(title or default, x=margin_l / width, y=1 - 0.05 / height, ha="left",
                 va="top", fontsize=10)
    handles = legend_handles(mistakes=any(m is not None for _, _, m in panels))
    handles += [Line2D([], [], color=REGION_COLOURS.get(region.kind, "tab:gray"), ls="--",
                       lw=0.9, label=f"{region.kind} outline"),
                Line2D([], [], color=WALL_LINE_COLOUR, ls=":", lw=1.0, label="wall line")]
    if len(doorways):
        handles.append(Line2D([], [], ls="none", marker="D", color=DOORWAY_COLOUR,
                              label="doorway"))
    fig.legend(handles=handles, loc="upper left",
               bbox_to_anchor=(margin_l / width - 0.01, 1 - 0.32 / height),
               ncol=min(len(handles), 3 if width < 9 else 4), frameon=False, fontsize=8)
    return fig


def plot_region(seg_map: SegmentMap, region_id: int, path: str | Path, *,
                doorways: Sequence[tuple[float, float]] = (), title: str = "") -> None:
    """Draw region ``region_id`` (see :func:`region_figure`) and save it to ``path``."""
    picture_format(path)  # fail on a bad extension before drawing
    save_figure(region_figure(seg_map, region_id, doorways=doorways, title=title), path)
