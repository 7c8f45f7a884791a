"""A hallway's outline: the rectangle of its frame that holds all of its segments."""

from __future__ import annotations

import numpy as np

from romap.segment_map import SegmentMap


def hallway_outline(seg_map: SegmentMap, hallway: int) -> np.ndarray | None:
    """(4, 2) counter-clockwise rectangle around hallway ``hallway``, or None without a frame.

    It spans the hallway's segments along the axis and the wider of the frame's width and the
    segments' reach across it, so that every member segment lies inside.
    """
    frame = seg_map.frames.get(hallway)
    members = seg_map.hallways == hallway
    if frame is None or not np.any(members):
        return None
    uv = frame.to_frame(np.concatenate([seg_map.starts[members], seg_map.ends[members]]))
    u_lo, u_hi = float(uv[:, 0].min()), float(uv[:, 0].max())
    half = max(0.5 * frame.width, float(np.abs(uv[:, 1]).max()))
    corners_uv = np.array([[u_lo, -half], [u_hi, -half], [u_hi, half], [u_lo, half]])
    axis, normal = np.asarray(frame.axis), np.asarray(frame.normal)
    return np.asarray(frame.origin) + corners_uv[:, :1] * axis + corners_uv[:, 1:] * normal
