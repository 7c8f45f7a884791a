"""The whole building in one picture: every segment by label, regions or hallway boxes, the path.

Colours follow :mod:`romap.plot.style` (Wall black dashed, Door red, Other green); segments
without a label are grey (darker inside a hallway or region than outside every one). Hallways
and regions are outlined and named as in map.json (``L0`` for hallway 0, ``R3 room`` for
region 3) and every colour and line has a legend entry. Doorways between regions (when given)
are orange diamonds. Laser points can be drawn behind.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from matplotlib.collections import LineCollection
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Patch

from romap.hallways.outline import hallway_outline
from romap.labels import UNLABELLED
from romap.plot import style as S  # noqa: N812
from romap.plot.hallways import draw_endpoints, draw_segments
from romap.plot.save import picture_format, save_figure
from romap.segment_map import NO_HALLWAY, NO_REGION, SegmentMap

#: Outline colour per region kind; hallways without regions use the hallway colour.
REGION_COLOURS = {"hallway": "tab:orange", "room": "tab:purple", "hall": "tab:cyan"}
UNLABELLED_INSIDE, UNLABELLED_OUTSIDE = "0.35", "0.75"
PATH_COLOUR, POINT_COLOUR, DOORWAY_COLOUR = "tab:blue", "#6baed6", "tab:orange"
#: Longest side of the overview (inches) and the most laser points drawn (a random subset).
OVERVIEW_SIZE = 14.0
MAX_POINTS = 200_000


def _outlines(seg_map: SegmentMap) -> list[tuple[str, str, np.ndarray]]:
    """(name, kind, outline) per region, or per hallway for maps without regions."""
    if seg_map.region_table:
        out = []
        for rid, region in sorted(seg_map.region_table.items()):
            if len(region.outline) < 3:
                continue
            name = f"L{region.hallway}" if region.kind == "hallway" and region.hallway >= 0 \
                else f"R{rid} {region.kind}"
            out.append((name, region.kind, np.asarray(region.outline, dtype=float)))
        return out
    boxes = [(f"L{h}", "hallway", hallway_outline(seg_map, h)) for h in seg_map.hallway_ids]
    return [(name, kind, box) for name, kind, box in boxes if box is not None]


def _in_a_part(seg_map: SegmentMap) -> np.ndarray:
    """(N,) bool: the segment belongs to a hallway or a region."""
    inside = seg_map.hallways != NO_HALLWAY
    if seg_map.regions is not None:
        inside |= seg_map.regions != NO_REGION
    return inside


def overview_figure(seg_map: SegmentMap, *, trajectory: np.ndarray | None = None,
                    points: np.ndarray | None = None, title: str = "",
                    use_truth: bool = False, seed: int = 0,
                    doorways: np.ndarray | None = None) -> Figure:
    """The overview figure (see the module docstring); ``points`` (M, 2) laser points,
    ``doorways`` (D, 2) doorway centres."""
    labels = seg_map.true_labels if use_truth else seg_map.labels
    outlines = _outlines(seg_map)
    # The view holds every segment and every region outline (free space seen by the laser can
    # reach past the last segment), so no region and no name is cut off.
    ends = np.vstack([seg_map.starts, seg_map.ends, *(o for _, _, o in outlines)]) \
        if len(seg_map) or outlines else np.zeros((1, 2))
    lo, hi = ends.min(axis=0), ends.max(axis=0)
    span = np.maximum(hi - lo, 1.0)
    scale = OVERVIEW_SIZE / span.max()
    fig = Figure(figsize=(max(span[0] * scale, 5.0), max(span[1] * scale, 3.5) + 0.9),
                 layout="constrained")
    ax = fig.add_subplot()
    handles: list[Line2D | Patch] = []
    if points is not None and len(points):
        shown = points
        if len(points) > MAX_POINTS:
            pick = np.random.default_rng(seed).choice(len(points), MAX_POINTS, replace=False)
            shown = points[np.sort(pick)]
        ax.scatter(shown[:, 0], shown[:, 1], s=0.6, color=POINT_COLOUR, linewidths=0, zorder=0)
        handles.append(Line2D([], [], ls="none", marker=".", color=POINT_COLOUR,
                              label="laser points"))
    if trajectory is not None and len(trajectory):
        ax.plot(trajectory[:, 0], trajectory[:, 1], "-", color=PATH_COLOUR, lw=0.5, alpha=0.6,
                zorder=1)
        handles.append(Line2D([], [], color=PATH_COLOUR, lw=0.8, label="robot path"))
    labelled = labels >= 0
    draw_segments(ax, seg_map.starts[labelled], seg_map.ends[labelled], labels[labelled])
    draw_endpoints(ax, seg_map.starts, seg_map.ends, np.where(labelled, labels, UNLABELLED))
    for value, line_style in S.LABEL_STYLES.items():
        if value != UNLABELLED and np.any(labels == value):
            line = Line2D([], [], color=line_style.color, lw=line_style.linewidth,
                          label=line_style.name)
            line.set_linestyle(line_style.linestyle)
            handles.append(line)
    inside = _in_a_part(seg_map)
    for mask, colour, what in ((~labelled & inside, UNLABELLED_INSIDE, "unlabelled"),
                               (~labelled & ~inside, UNLABELLED_OUTSIDE,
                                "unlabelled, in no hallway or region")):
        if np.any(mask):
            lines = np.stack([seg_map.starts[mask], seg_map.ends[mask]], axis=1)
            ax.add_collection(LineCollection(list(lines), colors=colour, linewidths=1.0,
                                             zorder=2))
            handles.append(Line2D([], [], color=colour, lw=1.0,
                                  label=f"{what} ({int(mask.sum())})"))
    kinds_drawn: set[str] = set()
    for name, kind, outline in outlines:
        ring = np.vstack([outline, outline[:1]])
        colour = REGION_COLOURS.get(kind, "tab:gray")
        ax.plot(ring[:, 0], ring[:, 1], "--", color=colour, lw=0.7, zorder=1)
        ax.text(*outline.mean(axis=0), name, color=colour, fontsize=9, ha="center",
                va="center", fontweight="bold", zorder=6)
        if kind not in kinds_drawn:
            kinds_drawn.add(kind)
            handles.append(Line2D([], [], color=colour, ls="--", lw=0.9,
                                  label=f"{kind} outline"))
    if doorways is not None and len(doorways):
        xy = np.asarray(doorways, dtype=float).reshape(-1, 2)
        ax.scatter(xy[:, 0], xy[:, 1], marker="D", s=14, color=DOORWAY_COLOUR, zorder=5,
                   linewidths=0, gid="doorways")
        handles.append(Line2D([], [], ls="none", marker="D", markersize=4, color=DOORWAY_COLOUR,
                              label=f"doorway between regions ({len(xy)})"))
    ax.set_xlim(lo[0] - 1, hi[0] + 1)
    ax.set_ylim(lo[1] - 1, hi[1] + 1)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(title or _default_title(seg_map), fontsize=9, loc="left")
    if handles:
        fig.legend(handles=handles, loc="outside lower center", ncol=min(len(handles), 5),
                   frameon=False, fontsize=8)
    return fig


def _default_title(seg_map: SegmentMap) -> str:
    n_in = int(_in_a_part(seg_map).sum())
    parts = f"{len(seg_map.hallway_ids)} hallways"
    if seg_map.region_table:
        parts = f"{len(seg_map.region_table)} regions ({parts})"
    return f"{len(seg_map)} segments, {parts}, {n_in} segments in them"


def plot_overview(seg_map: SegmentMap, path: str | Path, *,
                  trajectory: np.ndarray | None = None, points: np.ndarray | None = None,
                  title: str = "", use_truth: bool = False,
                  doorways: np.ndarray | None = None) -> None:
    """Draw the overview of ``seg_map`` and save it to ``path`` (.png, .svg or .pdf)."""
    picture_format(path)  # fail on a bad extension before drawing
    fig = overview_figure(seg_map, trajectory=trajectory, points=points, title=title,
                          use_truth=use_truth, doorways=doorways)
    save_figure(fig, path)
