"""Pictures of extracted maps: the whole building, and one hallway in its own frame.

Colours follow the paper's pictures: Wall black, Door red, Other green. Segments without a label
are drawn dark grey inside a hallway and light grey outside every hallway. Figures are rendered
off-screen (no pyplot state) and written atomically; the format follows the file extension.
"""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.collections import LineCollection
from matplotlib.figure import Figure

from romap.errors import RomapError
from romap.io.atomic import atomic_write_bytes
from romap.labels import Label
from romap.picture_names import (
    PICTURE_FORMATS,
    picture_format,
    picture_metadata,
    silence_intended_matplotlib_notes,
)
from romap.segment_map import NO_HALLWAY, HallwayFrame, SegmentMap

LABEL_COLOURS = {int(Label.WALL): "black", int(Label.DOOR): "red", int(Label.OTHER): "green"}
IN_HALLWAY_COLOUR = "0.35"
NO_HALLWAY_COLOUR = "0.75"
#: Picture file extensions the plots can write.
PICTURE_SUFFIXES = tuple(PICTURE_FORMATS)

silence_intended_matplotlib_notes()


def _colours(seg_map: SegmentMap, use_truth: bool = False) -> list[str]:
    labels = seg_map.true_labels if use_truth else seg_map.labels
    out = []
    for label, hall in zip(labels, seg_map.hallways, strict=True):
        if int(label) in LABEL_COLOURS:
            out.append(LABEL_COLOURS[int(label)])
        else:
            out.append(IN_HALLWAY_COLOUR if hall != NO_HALLWAY else NO_HALLWAY_COLOUR)
    return out


def _save(fig: Figure, path: str | Path) -> None:
    kind = picture_format(path)
    FigureCanvasAgg(fig)
    buffer = io.BytesIO()
    fig.savefig(buffer, format=kind, dpi=110, bbox_inches="tight",
                metadata=picture_metadata(kind))
    atomic_write_bytes(path, buffer.getvalue())


def _box(frame: HallwayFrame, extent: tuple[float, float]) -> np.ndarray:
    """Corners (5, 2) of a hallway's box: extent along the axis, width across."""
    axis, normal = np.asarray(frame.axis), np.asarray(frame.normal)
    origin = np.asarray(frame.origin)
    half = 0.5 * frame.width
    corners = [(extent[0], -half), (extent[1], -half), (extent[1], half), (extent[0], half),
               (extent[0], -half)]
    return np.array([origin + u * axis + v * normal for u, v in corners])


def plot_overview(seg_map: SegmentMap, path: str | Path, *, trajectory: np.ndarray | None = None,
                  title: str = "") -> None:
    """The whole map with hallway boxes and numbers, and the robot's path if given."""
    lo = np.minimum(seg_map.starts, seg_map.ends).min(axis=0) if len(seg_map) else np.zeros(2)
    hi = np.maximum(seg_map.starts, seg_map.ends).max(axis=0) if len(seg_map) else np.ones(2)
    span = np.maximum(hi - lo, 1.0)
    scale = 14.0 / span.max()
    fig = Figure(figsize=(max(span[0] * scale, 4.0), max(span[1] * scale, 3.0)))
    ax = fig.add_subplot()
    if trajectory is not None and len(trajectory):
        ax.plot(trajectory[:, 0], trajectory[:, 1], "-", color="tab:blue", lw=0.4, alpha=0.5)
    segments = np.stack([seg_map.starts, seg_map.ends], axis=1)
    ax.add_collection(LineCollection(list(segments), colors=_colours(seg_map), linewidths=1.0))
    for h in seg_map.hallway_ids:
        frame = seg_map.frames.get(h)
        if frame is None:
            continue
        sub = seg_map.hallway(h)
        u = frame.to_frame(np.vstack([sub.starts, sub.ends]))[:, 0]
        corners = _box(frame, (float(u.min()), float(u.max())))
        ax.plot(corners[:, 0], corners[:, 1], "--", color="tab:orange", lw=0.6)
        ax.text(*frame.origin, str(h), color="tab:orange", fontsize=10, ha="center",
                va="center", fontweight="bold")
    ax.set_xlim(lo[0] - 1, hi[0] + 1)
    ax.set_ylim(lo[1] - 1, hi[1] + 1)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    n_in = int(np.sum(seg_map.hallways != NO_HALLWAY))
    ax.set_title(title or f"{len(seg_map)} segments, {len(seg_map.hallway_ids)} hallways, "
                 f"{n_in} segments in hallways", fontsize=9)
    _save(fig, path)


def plot_hallway(seg_map: SegmentMap, hallway: int, path: str | Path, *,
                 use_truth: bool = False, title: str = "") -> None:
    """One hallway drawn in its own frame (axis horizontal), like the paper's pictures."""
    sub = seg_map.hallway(hallway)
    frame = seg_map.frames.get(hallway)
    if frame is None:
        msg = f"hallway {hallway} has no frame"
        raise RomapError(msg)
    a = frame.to_frame(sub.starts)
    b = frame.to_frame(sub.ends)
    pts = np.vstack([a, b]) if len(sub) else np.zeros((1, 2))
    span = np.maximum(np.ptp(pts, axis=0), 1.0)
    width = 16.0
    fig = Figure(figsize=(width, max(2.0, width * span[1] / span[0] + 0.8)))
    ax = fig.add_subplot()
    lines = list(np.stack([a, b], axis=1))
    ax.add_collection(LineCollection(lines, colors=_colours(sub, use_truth), linewidths=1.6))
    ax.axhline(0.0, color="tab:blue", lw=0.5, ls=":")
    ax.set_xlim(pts[:, 0].min() - 0.5, pts[:, 0].max() + 0.5)
    ax.set_ylim(pts[:, 1].min() - 0.5, pts[:, 1].max() + 0.5)
    ax.set_aspect("equal")
    ax.set_xlabel("along the hallway (m)")
    ax.set_ylabel("left (m)")
    counts = {lab.code: int(np.sum((sub.true_labels if use_truth else sub.labels) == lab))
              for lab in Label}
    shown = ", ".join(f"{n} {c}" for c, n in counts.items()) if any(counts.values()) else \
        "unlabelled"
    ax.set_title(title or f"hallway {hallway}: {len(sub)} segments ({shown}), "
                 f"width {frame.width:.2f} m", fontsize=9)
    _save(fig, path)
