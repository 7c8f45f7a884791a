"""Planar rigid motions ``(x, y, theta)`` for alignment: composition, inverse, relative poses and
the 4x4 matrices of the 3-D registration library (a 2-D scan lies in the plane z = 0)."""

from __future__ import annotations

import numpy as np

from romap.io._planar_tf import compose, wrap

__all__ = ["compose", "from_matrix", "inverse", "relative", "to_matrix", "transform", "wrap"]


def inverse(pose: np.ndarray) -> np.ndarray:
    """(N, 3) inverses of poses: ``compose(inverse(a), a)`` is the identity."""
    p = np.atleast_2d(np.asarray(pose, dtype=float))
    c, s = np.cos(p[:, 2]), np.sin(p[:, 2])
    x = -(c * p[:, 0] + s * p[:, 1])
    y = -(-s * p[:, 0] + c * p[:, 1])
    return np.stack([x, y, wrap(-p[:, 2])], axis=1)


def relative(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """(N, 3) pose of ``b`` in the frame of ``a`` (``a^-1 * b``)."""
    return compose(inverse(a), b)


def transform(pose: np.ndarray, points: np.ndarray) -> np.ndarray:
    """(K, 2) points given in the frame ``pose`` (one (3,) pose), expressed in its parent."""
    x, y, th = np.asarray(pose, dtype=float).reshape(3)
    c, s = np.cos(th), np.sin(th)
    pts = np.asarray(points, dtype=float).reshape(-1, 2)
    return np.stack([x + c * pts[:, 0] - s * pts[:, 1], y + s * pts[:, 0] + c * pts[:, 1]],
                    axis=1)


def to_matrix(pose: np.ndarray) -> np.ndarray:
    """The 4x4 homogeneous matrix of a planar pose (rotation about z)."""
    x, y, th = np.asarray(pose, dtype=float).reshape(3)
    m = np.eye(4)
    c, s = np.cos(th), np.sin(th)
    m[:2, :2] = [[c, -s], [s, c]]
    m[:2, 3] = [x, y]
    return m


def from_matrix(matrix: np.ndarray) -> np.ndarray:
    """The planar pose of a 4x4 rigid motion, projected onto the ground plane (z, roll and
    pitch dropped; the heading is that of the rotated x axis)."""
    m = np.asarray(matrix, dtype=float)
    return np.array([m[0, 3], m[1, 3], float(np.arctan2(m[1, 0], m[0, 0]))])
