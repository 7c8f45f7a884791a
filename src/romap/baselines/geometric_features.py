"""Local geometric features of each segment, computed from the map alone (no labels).

These feed the per-segment baseline classifiers. Each hallway is seen in its own frame
(:class:`~romap.segment_map.HallwayFrame`: ``u`` along the axis, ``v`` across, centre line at
``v = 0``); frames missing from the map are estimated from the hallway's segments. Segments
with ``NO_HALLWAY`` form one group with its own estimated frame.

Columns (:data:`FEATURE_NAMES`), all in metres or radians:

* ``log_length``: natural log of the segment length (m).
* ``axis_angle``: angle between the segment and the hallway axis, in [0, pi/2] (rad).
* ``offset_ratio``: ``|v|`` of the midpoint over the hallway's half width (1 = on the wall line).
* ``side_offset``: ``|v| - width/2`` (m); > 0 behind the nominal wall line, < 0 inside the hallway.
* ``local_offset``: ``|v|`` minus the length-weighted median ``|v|`` of the near-parallel
  segments (within :data:`PARALLEL_ANGLE`) on the same side within :data:`LOCAL_WINDOW` along the
  axis, the segment itself excluded; ``side_offset`` when there is no such segment (m).
* ``depth``: extent across the hallway, ``|v_end - v_start|`` (m).
* ``nearest_endpoint``: distance from either endpoint to the closest endpoint of another segment,
  capped at :data:`MAX_DISTANCE` (m).
* ``n_neighbours``: other segments with an endpoint within :data:`NEIGHBOUR_RADIUS` of one of
  this segment's endpoints (the paper's 40 cm neighbourhood).
"""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

from romap.hallways.frames import estimate_frame
from romap.segment_map import HallwayFrame, SegmentMap

FEATURE_NAMES = ("log_length", "axis_angle", "offset_ratio", "side_offset", "local_offset",
                 "depth", "nearest_endpoint", "n_neighbours")
#: Neighbourhood radius between endpoints (m), as in the paper.
NEIGHBOUR_RADIUS = 0.4
#: Half window along the axis for the local wall offset (m).
LOCAL_WINDOW = 4.0
#: Segments within this angle of the axis count as parallel (rad).
PARALLEL_ANGLE = np.deg2rad(20.0)
#: Cap on endpoint distances, so that isolated segments do not produce huge values (m).
MAX_DISTANCE = 5.0
_MIN_LENGTH = 1e-6


def segment_features(seg_map: SegmentMap) -> np.ndarray:
    """(N, len(FEATURE_NAMES)) float array of the features above, finite everywhere."""
    n = len(seg_map)
    out = np.zeros((n, len(FEATURE_NAMES)))
    if n == 0:
        return out
    for group in np.unique(seg_map.hallways):
        idx = np.flatnonzero(seg_map.hallways == group)
        frame = seg_map.frames.get(int(group)) or estimate_frame(seg_map.starts[idx],
                                                                 seg_map.ends[idx])
        out[idx] = _hallway_features(seg_map.starts[idx], seg_map.ends[idx], frame)
    return out


def _hallway_features(starts: np.ndarray, ends: np.ndarray, frame: HallwayFrame) -> np.ndarray:
    uv0, uv1 = frame.to_frame(starts), frame.to_frame(ends)
    lengths = np.maximum(np.hypot(*(ends - starts).T), _MIN_LENGTH)
    along, across = np.abs(uv1[:, 0] - uv0[:, 0]), np.abs(uv1[:, 1] - uv0[:, 1])
    angle = np.arctan2(across, along)
    mid = 0.5 * (uv0 + uv1)
    abs_v = np.abs(mid[:, 1])
    half = max(0.5 * frame.width, 1e-3)
    side_offset = abs_v - half
    local = _local_offsets(mid, abs_v, lengths, angle, side_offset)
    nearest, count = _endpoint_neighbours(starts, ends)
    return np.column_stack([np.log(lengths), angle, abs_v / half, side_offset, local,
                            across, nearest, count])


def _local_offsets(mid: np.ndarray, abs_v: np.ndarray, lengths: np.ndarray, angle: np.ndarray,
                   fallback: np.ndarray) -> np.ndarray:
    side = np.sign(mid[:, 1])
    parallel = angle <= PARALLEL_ANGLE
    out = fallback.copy()
    for i in range(len(mid)):
        near = (parallel & (side == side[i]) & (np.abs(mid[:, 0] - mid[i, 0]) <= LOCAL_WINDOW))
        near[i] = False
        if not np.any(near):
            continue
        values, weights = abs_v[near], lengths[near]
        order = np.argsort(values)
        cum = np.cumsum(weights[order])
        median = values[order][np.searchsorted(cum, 0.5 * cum[-1])]
        out[i] = abs_v[i] - median
    return out


def _endpoint_neighbours(starts: np.ndarray, ends: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    n = len(starts)
    points = np.concatenate([starts, ends])
    owner = np.concatenate([np.arange(n), np.arange(n)])
    if n == 1:
        return np.full(1, MAX_DISTANCE), np.zeros(1)
    tree = cKDTree(points)
    k = 3  # at most two of the three nearest points are the segment's own endpoints
    nearest = np.full(n, MAX_DISTANCE)
    dist, idx = tree.query(points, k=k)
    for col in range(k):
        foreign = owner[idx[:, col]] != owner
        d = np.where(foreign, np.minimum(dist[:, col], MAX_DISTANCE), MAX_DISTANCE)
        np.minimum.at(nearest, owner, d)
    pairs = tree.query_pairs(NEIGHBOUR_RADIUS, output_type="ndarray")
    linked = {(min(a, b), max(a, b)) for a, b in zip(owner[pairs[:, 0]], owner[pairs[:, 1]],
                                                      strict=True) if a != b}
    count = np.zeros(n)
    for a, b in linked:
        count[a] += 1
        count[b] += 1
    return nearest, count
