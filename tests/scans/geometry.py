"""Test helper: compare extracted segments with true wall lines."""

from __future__ import annotations

import numpy as np


def endpoint_error(seg: np.ndarray, wall: np.ndarray) -> float:
    """Largest end point distance between two segments (4,), either orientation."""
    a, b = seg[:2], seg[2:]
    p, q = wall[:2], wall[2:]
    same = max(np.hypot(*(a - p)), np.hypot(*(b - q)))
    flipped = max(np.hypot(*(a - q)), np.hypot(*(b - p)))
    return float(min(same, flipped))


def angle_error(seg: np.ndarray, wall: np.ndarray) -> float:
    """Angle between the two segments' lines (rad, in [0, pi/2])."""
    u = seg[2:] - seg[:2]
    v = wall[2:] - wall[:2]
    c = abs(u @ v) / (np.hypot(*u) * np.hypot(*v))
    return float(np.arccos(min(c, 1.0)))


def offset_error(seg: np.ndarray, wall: np.ndarray) -> float:
    """Largest distance of the segment's end points from the wall's line (m)."""
    p = wall[:2]
    v = wall[2:] - p
    n = np.array([-v[1], v[0]]) / np.hypot(*v)
    return float(max(abs((seg[:2] - p) @ n), abs((seg[2:] - p) @ n)))


def best_match(segments: np.ndarray, wall: np.ndarray) -> tuple[int, float]:
    """Index of the segment (K, 4) whose end points are closest to the wall's, and that error."""
    errors = [endpoint_error(s, wall) for s in segments]
    k = int(np.argmin(errors))
    return k, errors[k]


def as_rows(starts: np.ndarray, ends: np.ndarray) -> np.ndarray:
    """(K, 4) rows x1, y1, x2, y2."""
    return np.hstack([starts, ends])
