"""The picture of an alignment: the map before and after, the trajectories, and the loop
closures (accepted green, refused by registration grey, contradicting the map red)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from romap.align.aligner import AlignmentResult
from romap.scan_log import ScanLog

#: Points drawn per panel at most (evenly thinned), so that big logs stay quick to draw.
MAX_POINTS = 60_000


def _points(log: ScanLog, poses: np.ndarray, max_range: float) -> np.ndarray:
    scan = log.beam_scans()
    r = log.beam_ranges
    th = poses[scan, 2] + log.beam_angles
    with np.errstate(invalid="ignore"):
        ok = np.isfinite(r) & np.isfinite(th) & (r <= max_range)
    x = poses[scan, 0] + r * np.cos(th)
    y = poses[scan, 1] + r * np.sin(th)
    pts = np.column_stack([x[ok], y[ok]])
    step = max(1, len(pts) // MAX_POINTS)
    return pts[::step]


def plot_alignment(result: AlignmentResult, path: str | Path, *, title: str = "",
                   max_range: float = 15.0) -> None:
    """Write a two-panel picture (.png or .svg) of ``result`` to ``path``, atomically."""
    from matplotlib.figure import Figure  # noqa: PLC0415  (matplotlib on demand)

    from romap.plot.save import picture_format, save_figure  # noqa: PLC0415

    picture_format(path)
    log = result.log
    fig = Figure(figsize=(14, 7))
    panels = fig.subplots(1, 2)
    bad = set(result.contradicted)
    for ax, poses, name in ((panels[0], result.before, "before (log's poses)"),
                            (panels[1], log.laser_poses, "after alignment")):
        pts = _points(log, poses, max_range)
        ax.scatter(pts[:, 0], pts[:, 1], s=0.2, c="0.15", linewidths=0, rasterized=True)
        ax.plot(poses[:, 0], poses[:, 1], color="tab:blue", lw=0.8, label="trajectory")
        ax.set_title(name)
        ax.set_aspect("equal")
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
    after = log.laser_poses
    styles = {"accepted": ("tab:green", 1.0), "refused by registration": ("0.6", 0.5),
              "contradicting, rejected": ("tab:red", 1.2)}
    shown: set[str] = set()
    for k, c in enumerate(result.loops):
        kind = ("contradicting, rejected" if k in bad else
                "accepted" if c.accepted else "refused by registration")
        colour, width = styles[kind]
        panels[1].plot(after[[c.i, c.j], 0], after[[c.i, c.j], 1], color=colour, lw=width,
                       label=None if kind in shown else f"loop closure {kind}")
        shown.add(kind)
    panels[1].legend(loc="upper center", bbox_to_anchor=(0.5, -0.12), ncol=2, fontsize=8)
    if title:
        fig.suptitle(title)
    save_figure(fig, path)
