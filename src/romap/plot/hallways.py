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


def _panels(seg_map: SegmentMap, *, show_truth: bool, show_prediction: bool,
            confidence_alpha: bool) -> list[_Panel]:
    has_pred = show_prediction and bool(np.any(seg_map.labels >= 0))
    has_true = show_truth and bool(np.any(seg_map.true_labels >= 0))
    frames = assign_hallway_frames(seg_map).frames  # estimated where the map has none
    groups: list[tuple[int, str, HallwayFrame]] = [
        (h, f"L{h}", frames[h]) for h in seg_map.hallway_ids]
    if np.any(seg_map.hallways == NO_HALLWAY):
        groups.append((NO_HALLWAY, "no hallway (map frame)", _MAP_FRAME))
    panels = []
    for h, hall_name, frame in groups:
        idx = np.flatnonzero(seg_map.hallways == h)
        uv_s, uv_e = frame.to_frame(seg_map.starts[idx]), frame.to_frame(seg_map.ends[idx])
        both = np.vstack([uv_s, uv_e])
        pad = S.PANEL_PADDING
        limits = (both[:, 0].min() - pad, both[:, 0].max() + pad,
                  both[:, 1].min() - pad, both[:, 1].max() + pad)
        head = f"hallway {hall_name}" if h != NO_HALLWAY else hall_name
        truth = seg_map.true_labels[idx]
        if has_true:
            panels.append(_Panel(f"{head}: true labels", uv_s, uv_e, truth, None, None, limits))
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
            panels.append(_Panel(title, uv_s, uv_e, pred, alpha, mistakes, limits))
        if not (has_true or has_pred):
            unl = np.full(len(idx), UNLABELLED)
            panels.append(_Panel(f"{head}: unlabelled", uv_s, uv_e, unl, None, None, limits))
    return panels


def map_figure(seg_map: SegmentMap, *, title: str | None = None, show_truth: bool = True,
               show_prediction: bool = True, confidence_alpha: bool = False) -> Figure:
    """A figure with one panel per hallway (two, truth and prediction, when both exist).

    Args:
        seg_map: the map to draw; hallways without a frame get one estimated.
        title: figure title; default the file name of ``seg_map.source``.
        show_truth: draw a row of true labels (when the map has any).
        show_prediction: draw a row of predicted labels (when the map has any).
        confidence_alpha: make each predicted segment as opaque as the marginal of its label
            (from 0.25 at 1/3 to 1.0 at certainty); needs marginals.

    Raises:
        RomapError: ``confidence_alpha`` on a map without marginals, or the labels the map has
            are all left out (``show_truth=False`` with only true labels, or
            ``show_prediction=False`` with only predicted ones), which would draw grey panels.
    """
    if len(seg_map) == 0:
        raise ValueError("cannot plot an empty map")
    check_plot_options(seg_map, show_truth=show_truth, show_prediction=show_prediction,
                       confidence_alpha=confidence_alpha)
    name = Path(seg_map.source).name if seg_map.source else ""
    panels = _panels(seg_map, show_truth=show_truth, show_prediction=show_prediction,
                     confidence_alpha=confidence_alpha)
    spans_u = [p.limits[1] - p.limits[0] for p in panels]
    spans_v = [p.limits[3] - p.limits[2] for p in panels]
    scale = min(S.INCHES_PER_METRE,
                (S.MAX_FIGURE_WIDTH - S.LEFT_MARGIN - S.RIGHT_MARGIN) / max(spans_u),
                S.MAX_PANEL_HEIGHT / max(spans_v))
    width = max(S.MIN_FIGURE_WIDTH, scale * max(spans_u) + S.LEFT_MARGIN + S.RIGHT_MARGIN)
    heights = [max(S.MIN_PANEL_HEIGHT, scale * span) for span in spans_v]
    total = S.HEADER_HEIGHT + sum(h + S.PANEL_OVERHEAD for h in heights) + 0.25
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
    fig.axes[-1].set_xlabel("u along the hallway axis (m)")
    fig.suptitle(title if title is not None else name or "segment map", x=S.LEFT_MARGIN / width,
                 y=1 - 0.08 / total, ha="left", va="top", fontsize=12)
    fig.legend(handles=legend_handles(mistakes=any_mistakes), loc="upper right",
               bbox_to_anchor=(1 - S.RIGHT_MARGIN / width, 1 - 0.02 / total),
               ncol=4, frameon=False, fontsize=9)
    return fig


def _draw_panel(ax: Axes, panel: _Panel) -> None:
    draw_segments(ax, panel.starts, panel.ends, panel.labels, panel.alpha)
    if panel.mistakes is not None and panel.mistakes.any():
        mids = 0.5 * (panel.starts + panel.ends)[panel.mistakes]
        ax.scatter(mids[:, 0], mids[:, 1], **S.MISTAKE_STYLE)  # type: ignore[arg-type]
    umin, umax, vmin, vmax = panel.limits
    ax.set_xlim(umin, umax)
    ax.set_ylim(vmin, vmax)
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_ylabel("v (m)", fontsize=8)
    ax.tick_params(labelsize=7)
    ax.set_title(panel.title, loc="left", fontsize=9, pad=3)
    ax.grid(True, color="#e0e0e0", linewidth=0.5, zorder=0)
    ax.set_axisbelow(True)
