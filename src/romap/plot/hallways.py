"""Labelled hallways drawn like the paper's Figure 1 (middle), one panel per hallway and label set.

Each hallway is drawn in its own frame: ``u`` along the axis (horizontal), ``v`` across it
(vertical, left side up), equal aspect and one common metres-to-inches scale for every panel, so
long hallways give wide, short figures. With both true and predicted labels each hallway gets two
rows, truth above prediction, and the prediction row circles every mistake.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
from matplotlib.axes import Axes
from matplotlib.collections import LineCollection
from matplotlib.colors import to_rgba
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from romap.errors import RomapError
from romap.hallways.frames import assign_hallway_frames
from romap.labels import UNLABELLED
from romap.plot import style as S  # noqa: N812
from romap.segment_map import NO_HALLWAY, HallwayFrame, SegmentMap

_MAP_FRAME = HallwayFrame(origin=(0.0, 0.0), axis=(1.0, 0.0), width=1.0)


def draw_segments(ax: Axes, starts: np.ndarray, ends: np.ndarray, labels: np.ndarray,
                  alpha: np.ndarray | None = None) -> None:
    """Draw segments (N, 2) to (N, 2) on ``ax`` in the style of their labels.

    ``alpha`` (N,) in [0, 1] sets each segment's opacity (e.g. the marginal of its label).
    """
    labels = np.asarray(labels)
    for value, line_style in S.LABEL_STYLES.items():
        idx = np.flatnonzero(labels == value)
        if len(idx) == 0:
            continue
        colors = np.tile(to_rgba(line_style.color), (len(idx), 1))
        if alpha is not None:
            colors[:, 3] = np.clip(np.asarray(alpha, float)[idx], 0.0, 1.0)
        lines = np.stack([starts[idx], ends[idx]], axis=1)
        ax.add_collection(LineCollection(
            list(lines), colors=colors, linewidths=line_style.linewidth,
            linestyles=[line_style.linestyle], capstyle="butt", zorder=3 if value == 1 else 2,
            label=line_style.name))


def draw_endpoints(ax: Axes, starts: np.ndarray, ends: np.ndarray, labels: np.ndarray) -> None:
    """Small dots at both ends of every segment, in its label's colour."""
    labels = np.asarray(labels)
    for value, line_style in S.LABEL_STYLES.items():
        idx = np.flatnonzero(labels == value)
        if len(idx):
            points = np.vstack([starts[idx], ends[idx]])
            ax.scatter(points[:, 0], points[:, 1], s=S.ENDPOINT_SIZE, color=line_style.color,
                       linewidths=0, zorder=4, gid="endpoints")


def legend_handles(*, mistakes: bool) -> list[Line2D]:
    """Legend entries for the three labels (and the mistake marker)."""
    handles = []
    for value, line_style in S.LABEL_STYLES.items():
        if value != UNLABELLED:
            line = Line2D([], [], color=line_style.color, linewidth=line_style.linewidth,
                          label=line_style.name)
            line.set_linestyle(line_style.linestyle)
            handles.append(line)
    if mistakes:
        handles.append(Line2D([], [], linestyle="none", marker="o", markersize=10,
                              markerfacecolor="none", markeredgecolor=S.MISTAKE_COLOR,
                              markeredgewidth=1.6, label="mistake"))
    return handles


def check_plot_options(seg_map: SegmentMap, *, show_truth: bool = True,
                       show_prediction: bool = True, confidence_alpha: bool = False) -> None:
    """Raise :class:`RomapError` for options :func:`map_figure` cannot honour on ``seg_map``."""
    has_true = bool(np.any(seg_map.true_labels >= 0))
    has_pred = bool(np.any(seg_map.labels >= 0))
    if confidence_alpha and seg_map.marginals is None:
        raise RomapError("confidence shading needs marginals, and the map has none")
    if has_true and not has_pred and not show_truth:
        raise RomapError("the map has only true labels, and they are left out: nothing to draw")
    if has_pred and not has_true and not show_prediction:
        raise RomapError("the map has only predicted labels, and they are left out: nothing to "
                         "draw")


@dataclass
class _Panel:
    title: str
    starts: np.ndarray  # (n, 2) in the panel's frame
    ends: np.ndarray
    labels: np.ndarray
    alpha: np.ndarray | None
    mistakes: np.ndarray | None  # boolean mask, prediction rows only
    limits: tuple[float, float, float, float]  # umin, umax, vmin, vmax
    map_frame: bool = False  # drawn in map x/y (segments in no hallway), not hallway u/v


def _panels(seg_map: SegmentMap, *, show_truth: bool, show_prediction: bool,
            confidence_alpha: bool) -> list[_Panel]:
    has_pred = show_prediction and bool(np.any(seg_map.labels >= 0))
    has_true = show_truth and bool(np.any(seg_map.true_labels >= 0))
    frames = assign_hallway_frames(seg_map).frames  # estimated where the map has none
    groups: list[tuple[int, str, HallwayFrame]] = [
        (h, f"L{h}", frames[h]) for h in seg_map.hallway_ids]
    if np.any(seg_map.hallways == NO_HALLWAY):
        groups.append((NO_HALLWAY, "segments in no hallway (map x, y)", _MAP_FRAME))
    panels = []
    for h, hall_name, frame in groups:
        idx = np.flatnonzero(seg_map.hallways == h)
        uv_s, uv_e = frame.to_frame(seg_map.starts[idx]), frame.to_frame(seg_map.ends[idx])
        both = np.vstack([uv_s, uv_e])
        pad = S.PANEL_PADDING
        limits = (both[:, 0].min() - pad, both[:, 0].max() + pad,
                  both[:, 1].min() - pad, both[:, 1].max() + pad)
        head = f"hallway {hall_name}" if h != NO_HALLWAY else hall_name
        in_map = h == NO_HALLWAY
        truth = seg_map.true_labels[idx]
        if has_true:
            panels.append(_Panel(f"{head}: true labels", uv_s, uv_e, truth, None, None, limits,
                                 in_map))
        if has_pred:
            pred = seg_map.labels[idx]
            alpha = None
            if confidence_alpha and seg_map.marginals is not None:
                probs = seg_map.marginals[idx]
                alpha = np.where(pred >= 0, probs[np.arange(len(idx)), np.maximum(pred, 0)], 1.0)
                alpha = 0.25 + 0.75 * np.clip((alpha - 1 / 3) / (2 / 3), 0.0, 1.0)
            title = f"{head}: predicted labels"
            mistakes = None
            if has_true:
                mistakes = (pred >= 0) & (truth >= 0) & (pred != truth)
                wrong = int(mistakes.sum())
                title += f", {wrong} mistake{'s' * (wrong != 1)} of {len(idx)}"
            panels.append(_Panel(title, uv_s, uv_e, pred, alpha, mistakes, limits, in_map))
        if not (has_true or has_pred):
            unl = np.full(len(idx), UNLABELLED)
            panels.append(_Panel(f"{head}: unlabelled", uv_s, uv_e, unl, None, None, limits,
                                 in_map))
    return panels


def _rows(panel: _Panel, row_span: float) -> list[_Panel]:
    """``panel`` cut into equal rows of at most ``row_span`` metres along u, each overlapping the
    next by ``style.ROW_OVERLAP``."""
    umin, umax, vmin, vmax = panel.limits
    n_rows = max(1, int(np.ceil((umax - umin - S.ROW_OVERLAP) / (row_span - S.ROW_OVERLAP))))
    if n_rows == 1:
        return [panel]
    step = (umax - umin - S.ROW_OVERLAP) / n_rows  # equal rows, each overlapping the next
    rows = []
    for k in range(n_rows):
        lo = umin + k * step
        hi = min(lo + step + S.ROW_OVERLAP, umax)
        title = f"{panel.title} (row {k + 1} of {n_rows}, u {lo:.0f} to {hi:.0f} m)"
        rows.append(_Panel(title, panel.starts, panel.ends, panel.labels, panel.alpha,
                           panel.mistakes, (lo, hi, vmin, vmax), panel.map_frame))
    return rows


def map_figure(seg_map: SegmentMap, *, title: str | None = None, show_truth: bool = True,
               show_prediction: bool = True, confidence_alpha: bool = False) -> Figure:
    """A figure with one panel per hallway (two, truth and prediction, when both exist).

    Every panel is drawn at the same fixed scale (``style.INCHES_PER_METRE``); a hallway too
    long for one row is split into several rows along its axis. Segment ends are dotted so that
    each segment's extent shows even where walls are dashed.

    Args:
        seg_map: the map to draw; hallways without a frame get one estimated.
        title: figure title; default the file name of ``seg_map.source``.
        show_truth: draw a row of true labels (when the map has any).
        show_prediction: draw a row of predicted labels (when the map has any).
        confidence_alpha: make each predicted segment as opaque as the marginal of its label
            (from 0.25 at 1/3 to 1.0 at certainty, with a key in the legend); needs marginals.

    Raises:
        RomapError: ``confidence_alpha`` on a map without marginals, the labels the map has
            are all left out (``show_truth=False`` with only true labels, or
            ``show_prediction=False`` with only predicted ones), or a picture taller than
            ``style.MAX_FIGURE_HEIGHT`` (too many hallways for one figure).
    """
    if len(seg_map) == 0:
        raise ValueError("cannot plot an empty map")
    check_plot_options(seg_map, show_truth=show_truth, show_prediction=show_prediction,
                       confidence_alpha=confidence_alpha)
    name = Path(seg_map.source).name if seg_map.source else ""
    panels = _panels(seg_map, show_truth=show_truth, show_prediction=show_prediction,
                     confidence_alpha=confidence_alpha)
    spans_v = [p.limits[3] - p.limits[2] for p in panels]
    scale = min(S.INCHES_PER_METRE, S.MAX_PANEL_HEIGHT / max(spans_v))
    row_span = (S.MAX_FIGURE_WIDTH - S.LEFT_MARGIN - S.RIGHT_MARGIN) / scale
    panels = [row for panel in panels for row in _rows(panel, row_span)]
    spans_u = [p.limits[1] - p.limits[0] for p in panels]
    spans_v = [p.limits[3] - p.limits[2] for p in panels]
    width = max(S.MIN_FIGURE_WIDTH, scale * max(spans_u) + S.LEFT_MARGIN + S.RIGHT_MARGIN)
    heights = [max(S.MIN_PANEL_HEIGHT, scale * span) for span in spans_v]
    total = S.HEADER_HEIGHT + sum(h + S.PANEL_OVERHEAD for h in heights) + 0.25
    if total > S.MAX_FIGURE_HEIGHT:
        msg = (f"the picture would be {total:.0f} inches tall ({len(panels)} panel rows for "
               f"{len(seg_map.hallway_ids)} hallways); draw fewer hallways at a time (romap map "
               "writes one picture per hallway)")
        raise RomapError(msg)
    fig = Figure(figsize=(width, total), layout=None)
    top = total - S.HEADER_HEIGHT
    any_mistakes = False
    for panel, height in zip(panels, heights, strict=True):
        top -= 0.3  # room for the panel title
        data_w = scale * (panel.limits[1] - panel.limits[0])
        ax = fig.add_axes((S.LEFT_MARGIN / width, (top - height) / total, data_w / width,
                           height / total))
        top -= height + S.PANEL_OVERHEAD - 0.3
        _draw_panel(ax, panel)
        any_mistakes = any_mistakes or panel.mistakes is not None
    fig.suptitle(title if title is not None else name or "segment map", x=S.LEFT_MARGIN / width,
                 y=1 - 0.05 / total, ha="left", va="top", fontsize=12)
    handles = legend_handles(mistakes=any_mistakes)
    if confidence_alpha:
        handles += confidence_handles()
    fig.legend(handles=handles, loc="upper left",
               bbox_to_anchor=(S.LEFT_MARGIN / width - 0.01, 1 - 0.3 / total),
               ncol=len(handles), frameon=False, fontsize=8, handlelength=2.5,
               columnspacing=1.2)
    return fig


def confidence_handles() -> list[Line2D]:
    """Legend key of the confidence shading: opacity of a line against its label's marginal."""
    return [Line2D([], [], color="black", alpha=0.25 + 0.75 * (p - 1 / 3) / (2 / 3),
                   linewidth=2.0, label=f"p = {p:.2f}") for p in (1 / 3, 2 / 3, 1.0)]


def _draw_panel(ax: Axes, panel: _Panel) -> None:
    draw_segments(ax, panel.starts, panel.ends, panel.labels, panel.alpha)
    draw_endpoints(ax, panel.starts, panel.ends, panel.labels)
    if panel.mistakes is not None and panel.mistakes.any():
        mids = 0.5 * (panel.starts + panel.ends)[panel.mistakes]
        ax.scatter(mids[:, 0], mids[:, 1], gid="mistakes",
                   **S.MISTAKE_STYLE)  # type: ignore[arg-type]
    umin, umax, vmin, vmax = panel.limits
    ax.set_xlim(umin, umax)
    ax.set_ylim(vmin, vmax)
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x (m)" if panel.map_frame else "u along the hallway (m)", fontsize=8,
                  labelpad=1)
    ax.set_ylabel("y (m)" if panel.map_frame else "v, left (m)", fontsize=8)
    ax.tick_params(labelsize=7)
    ax.set_title(panel.title, loc="left", fontsize=9, pad=3)
    ax.grid(True, color="#e0e0e0", linewidth=0.5, zorder=0)
    ax.set_axisbelow(True)
