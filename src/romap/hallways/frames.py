"""Hallway frames estimated from segment geometry alone.

A hallway's axis is its dominant segment direction (length-squared weighted, so that long walls
outvote short perpendicular clutter), found as the peak of a smoothed histogram of doubled angles
and refined by a circular mean of the near-parallel segments. The two sides are the best
two-cluster split of the perpendicular offsets of the near-parallel segments; the centre line runs
midway between the clusters' weighted medians.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from romap.segment_map import LEFT, NO_SIDE, RIGHT, HallwayFrame, SegmentMap

#: Segments within this angle of the axis count as parallel (radians).
PARALLEL_TOLERANCE = np.deg2rad(20.0)
#: Two offset clusters closer than this are one wall, not two sides (metres).
MIN_HALLWAY_WIDTH = 0.6
#: Width assumed when only one side of a hallway is seen (metres).
NOMINAL_HALLWAY_WIDTH = 2.0


def dominant_direction(starts: np.ndarray, ends: np.ndarray) -> np.ndarray:
    """Unit axis of the dominant direction of segments, pointing to positive x (or y)."""
    vec = np.asarray(ends, float) - np.asarray(starts, float)
    lengths = np.hypot(vec[:, 0], vec[:, 1])
    weights = lengths**2
    doubled = np.mod(2.0 * np.arctan2(vec[:, 1], vec[:, 0]), 2 * np.pi)
    bins = 72
    hist, _ = np.histogram(doubled, bins=bins, range=(0, 2 * np.pi), weights=weights)
    kernel = np.array([1.0, 4.0, 6.0, 4.0, 1.0])
    padded = np.concatenate([hist[-2:], hist, hist[:2]])
    smooth = np.convolve(padded, kernel, mode="valid")
    peak = (np.argmax(smooth) + 0.5) * 2 * np.pi / bins
    near = np.abs(np.angle(np.exp(1j * (doubled - peak)))) <= 2 * PARALLEL_TOLERANCE
    mean = np.sum(weights[near] * np.exp(1j * doubled[near]))
    angle = 0.5 * np.angle(mean) if abs(mean) > 0 else 0.5 * peak
    axis = np.array([np.cos(angle), np.sin(angle)])
    if axis[0] < -1e-12 or (abs(axis[0]) <= 1e-12 and axis[1] < 0):
        axis = -axis
    return axis


def _best_split(values: np.ndarray, weights: np.ndarray) -> int:
    """Index k such that sorted values[:k] | values[k:] minimise weighted within-cluster SSE."""
    w_cum = np.cumsum(weights)
    wv_cum = np.cumsum(weights * values)
    wvv_cum = np.cumsum(weights * values**2)
    total_w, total_wv, total_wvv = w_cum[-1], wv_cum[-1], wvv_cum[-1]
    best_k, best_cost = 1, np.inf
    for k in range(1, len(values)):
        if values[k] == values[k - 1]:
            continue
        wl, wr = w_cum[k - 1], total_w - w_cum[k - 1]
        if wl <= 0 or wr <= 0:
            continue
        sl, sr = wv_cum[k - 1], total_wv - wv_cum[k - 1]
        ql, qr = wvv_cum[k - 1], total_wvv - wvv_cum[k - 1]
        cost = (ql - sl * sl / wl) + (qr - sr * sr / wr)
        if cost < best_cost:
            best_k, best_cost = k, cost
    return best_k


def _weighted_median(values: np.ndarray, weights: np.ndarray) -> float:
    order = np.argsort(values)
    cum = np.cumsum(weights[order])
    return float(values[order][np.searchsorted(cum, 0.5 * cum[-1])])


def estimate_frame(starts: np.ndarray, ends: np.ndarray) -> HallwayFrame:
    """The frame (centre-line origin, axis, width) of one hallway's segments."""
    starts = np.asarray(starts, float).reshape(-1, 2)
    ends = np.asarray(ends, float).reshape(-1, 2)
    if len(starts) == 0:
        return HallwayFrame((0.0, 0.0), (1.0, 0.0), NOMINAL_HALLWAY_WIDTH)
    axis = dominant_direction(starts, ends)
    normal = np.array([-axis[1], axis[0]])
    vec = ends - starts
    lengths = np.hypot(vec[:, 0], vec[:, 1])
    mids = 0.5 * (starts + ends)
    ref = np.average(mids, axis=0, weights=lengths) if lengths.sum() > 0 else mids.mean(axis=0)
    offsets = (mids - ref) @ normal
    cos_to_axis = np.abs(vec @ axis) / np.maximum(lengths, 1e-12)
    parallel = cos_to_axis >= np.cos(PARALLEL_TOLERANCE)
    if parallel.sum() < 2:
        parallel = np.ones(len(starts), dtype=bool)
    values, weights = offsets[parallel], np.maximum(lengths[parallel], 1e-9)
    order = np.argsort(values)
    values, weights = values[order], weights[order]
    if len(values) >= 2 and values[-1] > values[0]:
        k = _best_split(values, weights)
        low = _weighted_median(values[:k], weights[:k])
        high = _weighted_median(values[k:], weights[k:])
    else:
        low = high = float(values[0])
    if high - low >= MIN_HALLWAY_WIDTH:
        centre, width = 0.5 * (low + high), high - low
    else:
        # One wall seen: put the centre line half a nominal width to its left.
        wall = _weighted_median(values, weights)
        centre, width = wall + 0.5 * NOMINAL_HALLWAY_WIDTH, NOMINAL_HALLWAY_WIDTH
    origin = ref + centre * normal
    return HallwayFrame(
        origin=(float(origin[0]), float(origin[1])),
        axis=(float(axis[0]), float(axis[1])),
        width=float(width),
    )


def sides_in_frame(frame: HallwayFrame, starts: np.ndarray, ends: np.ndarray) -> np.ndarray:
    """LEFT or RIGHT for each segment, by the side of the centre line its midpoint lies on."""
    mids = 0.5 * (np.asarray(starts, float) + np.asarray(ends, float))
    v = frame.to_frame(mids)[:, 1]
    return np.where(v >= 0.0, LEFT, RIGHT).astype(np.int8)


def assign_hallway_frames(seg_map: SegmentMap, *, overwrite_sides: bool = False) -> SegmentMap:
    """A copy of ``seg_map`` with a frame for every hallway and a side for every hallway segment.

    Frames the map already has are kept; missing ones are estimated from the hallway's segments.
    Only segments whose side is ``NO_SIDE`` get one from their hallway's frame, unless
    ``overwrite_sides`` recomputes them all. Used by every map reader (a hand-written CSV may give
    only ``id,x1,y1,x2,y2,hallway``) and by the plots.
    """
    frames = dict(seg_map.frames)
    sides = seg_map.sides.copy()
    for h in seg_map.hallway_ids:
        idx = np.flatnonzero(seg_map.hallways == h)
        frame = frames.get(h) or estimate_frame(seg_map.starts[idx], seg_map.ends[idx])
        frames[h] = frame
        todo = idx if overwrite_sides else idx[sides[idx] == NO_SIDE]
        if len(todo):
            sides[todo] = sides_in_frame(frame, seg_map.starts[todo], seg_map.ends[todo])
    return replace(seg_map, frames=frames, sides=sides)
