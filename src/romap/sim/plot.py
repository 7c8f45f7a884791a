"""Pictures of a simulated world: labelled surfaces, the trajectory and a few scans.

Colours follow the paper's ground-truth pictures (black wall, red door, green other). The figure
is drawn in the hallway's frame (axis horizontal) so that a long hallway fills a wide, short
picture; written atomically as PNG or SVG by extension, with the Agg backend (no window).
"""

from __future__ import annotations

import io
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.figure import Figure

from romap.errors import RomapError
from romap.io.atomic import atomic_write_bytes
from romap.labels import Label
from romap.scan_log import ScanLog
from romap.segment_map import HallwayFrame, SegmentMap
from romap.sim.world import World

COLOURS = {Label.WALL: "black", Label.DOOR: "red", Label.OTHER: "green"}


def _frame(world: World) -> HallwayFrame:
    if world.hallways:
        return world.hallways[0].frame
    return HallwayFrame((0.0, 0.0), (1.0, 0.0), 2.0)


def _draw_lines(ax: plt.Axes, frame: HallwayFrame, starts: np.ndarray, ends: np.ndarray,
                labels: np.ndarray, *, width: float = 1.8, alpha: float = 1.0) -> None:
    a, b = frame.to_frame(starts), frame.to_frame(ends)
    for lab, colour in COLOURS.items():
        k = labels == lab
        for p, q in zip(a[k], b[k], strict=True):
            ax.plot([p[0], q[0]], [p[1], q[1]], color=colour, lw=width, alpha=alpha,
                    solid_capstyle="butt")


def world_figure(world: World, log: ScanLog | None = None, *, n_scans: int = 4,
                 seg_map: SegmentMap | None = None, title: str | None = None,
                 crop: float | None = None) -> Figure:
    """A figure of the world (top) and, when ``seg_map`` is given, its labelled segments
    below; ``crop`` (metres) limits the view to that far beyond the hallway walls."""
    frame = _frame(world)
    surf = world.surfaces()
    rows = 1 if seg_map is None else 2
    uv = np.concatenate([frame.to_frame(surf.starts), frame.to_frame(surf.ends)])
    lo, hi = uv.min(axis=0) - 0.5, uv.max(axis=0) + 0.5
    if crop is not None:  # the hallway band only: long hallways stay readable
        lo[1], hi[1] = max(lo[1], -frame.width / 2 - crop), min(hi[1], frame.width / 2 + crop)
    span = hi - lo
    fig_w = 14.0
    height = min(max(fig_w * span[1] / span[0] * rows * 1.15 + 1.0, 2.5), 10.0)
    fig, axes = plt.subplots(rows, 1, figsize=(fig_w, height), squeeze=False, sharex=True)
    ax = axes[0, 0]
    _draw_lines(ax, frame, surf.starts, surf.ends, surf.labels)
    if len(world.trajectory):
        t = frame.to_frame(world.trajectory[:, 1:3])
        ax.plot(t[:, 0], t[:, 1], color="tab:blue", lw=0.8, label="trajectory")
    if log is not None and len(log) and n_scans > 0:
        for k, i in enumerate(np.linspace(0, len(log) - 1, n_scans).round().astype(int)):
            pts = frame.to_frame(log.points(int(i)))
            o = frame.to_frame(log.laser_poses[i, :2][None])[0]
            ax.plot(pts[:, 0], pts[:, 1], ".", ms=1.5, color=f"C{(k % 8) + 1}", alpha=0.7)
            ax.plot(o[0], o[1], "^", ms=5, color=f"C{(k % 8) + 1}")
    ax.set_title(title or f"world {world.name} (style {world.style}): black wall, red door, "
                 "green other; blue trajectory; dots: a few scans", fontsize=9)
    if seg_map is not None:
        ax2 = axes[1, 0]
        labels = seg_map.labels if np.any(seg_map.labels >= 0) else seg_map.true_labels
        _draw_lines(ax2, frame, seg_map.starts, seg_map.ends, labels)
        if np.any(seg_map.labels >= 0) and np.any(seg_map.true_labels >= 0):
            wrong = (seg_map.labels != seg_map.true_labels) & (seg_map.true_labels >= 0)
            mids = frame.to_frame(seg_map.midpoints[wrong])
            ax2.plot(mids[:, 0], mids[:, 1], "o", mfc="none", mec="orange", ms=9,
                     label=f"{int(wrong.sum())} wrong")
            ax2.legend(loc="upper right", fontsize=8)
        kind = "predicted" if np.any(seg_map.labels >= 0) else "true"
        ax2.set_title(f"extracted segments, {kind} labels "
                      "(orange circle: label differs from the truth)", fontsize=9)
    for a in axes[:, 0]:
        a.set_xlim(lo[0], hi[0])
        a.set_ylim(lo[1], hi[1])
        a.set_aspect("equal")
        a.set_ylabel("v [m]")
        a.tick_params(labelsize=8)
    axes[-1, 0].set_xlabel("u along the hallway [m]")
    fig.tight_layout()
    return fig


def save_figure(fig: Figure, path: str | Path) -> None:
    """Save a figure atomically as PNG or SVG (by extension) and close it."""
    suffix = Path(path).suffix.lower()
    if suffix not in (".png", ".svg"):
        plt.close(fig)
        raise RomapError(f"{path}: picture must end in .png or .svg")
    buf = io.BytesIO()
    fig.savefig(buf, format=suffix[1:], dpi=110)
    plt.close(fig)
    atomic_write_bytes(path, buf.getvalue())


def plot_world(world: World, path: str | Path, log: ScanLog | None = None,
               **kwargs: object) -> None:
    """Draw :func:`world_figure` to ``path``."""
    save_figure(world_figure(world, log, **kwargs), path)  # type: ignore[arg-type]
