"""The document the page draws: segments with truth, prediction and marginals, outlines.

Hallways are outlined by the rectangle of their segments in the hallway's own frame (axis and
normal of :class:`~romap.segment_map.HallwayFrame`); regions, when the map has them, by their
polygon. Everything is plain JSON types, metres in the map frame.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from romap.io.records import label_code, side_name
from romap.segment_map import NO_HALLWAY, SegmentMap


def hallway_outlines(seg_map: SegmentMap) -> list[dict[str, Any]]:
    """One closed rectangle per hallway with a frame: its segments' extent along and across."""
    out = []
    for h, frame in sorted(seg_map.frames.items()):
        idx = np.flatnonzero(seg_map.hallways == h)
        if not len(idx):
            continue
        pts = np.concatenate([seg_map.starts[idx], seg_map.ends[idx]])
        uv = frame.to_frame(pts)
        (u0, v0), (u1, v1) = uv.min(axis=0), uv.max(axis=0)
        corners = np.array([[u0, v0], [u1, v0], [u1, v1], [u0, v1]])
        ax, nr = np.asarray(frame.axis), np.asarray(frame.normal)
        xy = np.asarray(frame.origin) + corners[:, :1] * ax + corners[:, 1:] * nr
        out.append({"id": int(h), "kind": "hallway", "outline": xy.round(4).tolist()})
    return out


def region_outlines(seg_map: SegmentMap) -> list[dict[str, Any]]:
    """The polygon of every region of ``region_table`` (empty when regions were not found)."""
    return [{"id": int(r.id), "kind": r.kind, "outline": np.asarray(r.outline).round(4).tolist()}
            for _, r in sorted(seg_map.region_table.items())]


def map_payload(seg_map: SegmentMap, predicted: SegmentMap, suggestions: list[str], *,
                name: str, fingerprint: str) -> dict[str, Any]:
    """The ``/api/map`` document: ``predicted`` gives labels and marginals, ``seg_map`` truth."""
    lengths = seg_map.lengths
    marginals = predicted.marginals
    segments = []
    for i, seg_id in enumerate(seg_map.ids):
        hall = int(seg_map.hallways[i])
        segments.append({
            "id": seg_id,
            "a": [float(v) for v in seg_map.starts[i]],
            "b": [float(v) for v in seg_map.ends[i]],
            "length": float(lengths[i]),
            "hallway": None if hall == NO_HALLWAY else hall,
            "side": side_name(seg_map.sides[i]),
            "truth": label_code(seg_map.true_labels[i]),
            "label": label_code(predicted.labels[i]),
            "marginals": None if marginals is None else [float(p) for p in marginals[i]],
        })
    return {"name": name, "fingerprint": fingerprint, "segments": segments,
            "outlines": hallway_outlines(seg_map) + region_outlines(seg_map),
            "suggestions": suggestions}
