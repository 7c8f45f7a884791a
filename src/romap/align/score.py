"""The misalignment score: how well a log's scans agree with the map fused from them.

Score = the share of laser returns (within the extraction's range) lying within ``distance``
(5 cm) of a fused segment. Scans taken at correct poses fall on the walls they produced; scans
at drifted poses smear, double or rotate walls, so fewer returns lie on any fused segment. On
the six shared SLAM-corrected logs the score is 0.74-0.82, on the two raw odometry logs
0.36-0.45 (``docs/alignment.md``); below :data:`WARN_BELOW` ``romap map`` and ``romap extract``
warn. Needs no optional package.
"""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

from romap.scan_log import ScanLog
from romap.segment_map import SegmentMap

#: Returns within this many metres of a fused segment count as agreeing with the map.
SCORE_DISTANCE = 0.05
#: A map whose score is below this gets a ``warning:`` line (fixed before any evaluation, between
#: the hand-measured scores of corrected, about 0.8, and raw logs, below 0.5).
WARN_BELOW = 0.6
#: Neighbouring segment samples examined per return.
_NEIGHBOURS = 8


def _point_segment_distance(points: np.ndarray, starts: np.ndarray,
                            ends: np.ndarray) -> np.ndarray:
    """Distance of each point to its own segment (all arrays (N, 2))."""
    d = ends - starts
    length2 = np.einsum("ij,ij->i", d, d)
    with np.errstate(invalid="ignore", divide="ignore"):
        t = np.einsum("ij,ij->i", points - starts, d) / length2
    t = np.clip(np.nan_to_num(t), 0.0, 1.0)
    closest = starts + t[:, None] * d
    return np.hypot(*(points - closest).T)


def returns_for_score(log: ScanLog, max_range: float, max_scans: int = 1000) -> np.ndarray:
    """(P, 2) world-frame returns within ``max_range`` of at most ``max_scans`` evenly spread
    scans (all scans of shorter logs)."""
    if len(log) == 0:
        return np.zeros((0, 2))
    chosen = np.unique(np.linspace(0, len(log) - 1, min(len(log), max_scans)).round().astype(int))
    picked = log.subset(chosen)
    scan = picked.beam_scans()
    r, a = picked.beam_ranges, picked.beam_angles
    th = picked.laser_poses[scan, 2] + a
    with np.errstate(invalid="ignore"):
        ok = np.isfinite(r) & np.isfinite(th) & (r <= max_range)
    x = picked.laser_poses[scan, 0] + r * np.cos(th)
    y = picked.laser_poses[scan, 1] + r * np.sin(th)
    return np.column_stack([x[ok], y[ok]])


def misalignment_score(log: ScanLog, seg_map: SegmentMap, *, distance: float = SCORE_DISTANCE,
                       max_range: float | None = None) -> float:
    """Share in [0, 1] of the returns of ``log`` within ``distance`` of a segment of ``seg_map``
    (the map fused from the log); NaN when the log has no return. ``max_range`` defaults to the
    line extraction's (returns farther were never fused into segments)."""
    if max_range is None:
        from romap.scans.extract import ExtractParams  # noqa: PLC0415

        max_range = ExtractParams().max_range
    points = returns_for_score(log, max_range)
    if len(points) == 0:
        return float("nan")
    if len(seg_map) == 0:
        return 0.0
    starts, ends = np.asarray(seg_map.starts, float), np.asarray(seg_map.ends, float)
    spacing = distance / 2.0
    counts = np.maximum(1, np.ceil(np.hypot(*(ends - starts).T) / spacing)).astype(int)
    owner = np.repeat(np.arange(len(starts)), counts + 1)
    t = np.concatenate([np.linspace(0.0, 1.0, c + 1) for c in counts])
    samples = starts[owner] + t[:, None] * (ends - starts)[owner]
    k = min(_NEIGHBOURS, len(samples))
    d, idx = cKDTree(samples).query(points, k=k, distance_upper_bound=distance + spacing)
    d, idx = d.reshape(len(points), k), idx.reshape(len(points), k)
    best = np.full(len(points), np.inf)
    for column in range(k):
        near = np.isfinite(d[:, column])
        seg = owner[idx[near, column]]
        exact = _point_segment_distance(points[near], starts[seg], ends[seg])
        best[near] = np.minimum(best[near], exact)
    return float(np.mean(best <= distance))


def score_log(log: ScanLog) -> float:
    """:func:`misalignment_score` of ``log`` against the segment map fused from it with the
    default extraction and fusion parameters (as ``romap extract`` does)."""
    from romap.scans.extract import extract_lines  # noqa: PLC0415
    from romap.scans.fusion import fuse_lines  # noqa: PLC0415

    return misalignment_score(log, fuse_lines(extract_lines(log), source=log.source))


def warning_line(score: float, verb: str) -> str | None:
    """The ``warning:`` line for a map with misalignment score ``score`` (None when fine)."""
    if not np.isfinite(score) or score >= WARN_BELOW:
        return None
    return (f"warning: only {score:.0%} of the laser returns lie within "
            f"{SCORE_DISTANCE * 100:.0f} cm of the map (below {WARN_BELOW:.0%}): the scans look "
            f"misaligned (raw odometry?); run 'romap {verb} --align' or 'romap align' first")
