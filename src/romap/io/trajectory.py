"""TUM trajectory files: one pose a line, ``t x y z qx qy qz qw`` (seconds, metres, unit
quaternion ``x y z w``), ``#`` comments; fields separated by spaces, tabs or commas.

Only the planar part is kept: ``(t, x, y, yaw)`` with yaw the heading about the z axis.
"""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np

from romap.errors import InputError
from romap.io.atomic import atomic_write_text, read_text
from romap.io.numbers import parse_decimal

FIELDS = ("t", "x", "y", "z", "qx", "qy", "qz", "qw")
_SPLIT = re.compile(r"[\s,]+")


def quaternion_yaw(qx: np.ndarray | float, qy: np.ndarray | float, qz: np.ndarray | float,
                   qw: np.ndarray | float) -> np.ndarray:
    """Heading (rotation about z, radians in [-pi, pi]) of quaternions; need not be unit
    (NaN for absurd ones whose squares overflow)."""
    with np.errstate(over="ignore", invalid="ignore"):
        return np.arctan2(2.0 * (np.multiply(qw, qz) + np.multiply(qx, qy)),
                          np.multiply(qw, qw) + np.multiply(qx, qx)
                          - np.multiply(qy, qy) - np.multiply(qz, qz))


def parse_tum(text: str, path: str | Path | None = None) -> np.ndarray:
    """(T, 4) rows ``t, x, y, yaw`` of a TUM trajectory text, sorted by time (stable).

    Raises :class:`InputError` naming the line for a wrong field count, a field that is not a
    finite number, or a zero quaternion, and for a text without poses.
    """
    rows: list[tuple[float, float, float, float]] = []
    for number, raw in enumerate(text.splitlines(), start=1):
        line = raw.strip()
        if not line or line.startswith("#"):
            continue
        tokens = _SPLIT.split(line)
        if len(tokens) != len(FIELDS):
            msg = f"expected 8 fields '{' '.join(FIELDS)}', got {len(tokens)}"
            raise InputError(path, msg, number)
        values = []
        for name, token in zip(FIELDS, tokens, strict=True):
            value = parse_decimal(token)  # plain decimals: float() reads 1_0 as 10
            if value is None:
                shown = token if len(token) <= 24 else token[:21] + "..."
                raise InputError(path, f"field '{name}' is not a number {shown!r}", number)
            if not math.isfinite(value):
                raise InputError(path, f"field '{name}' is not finite: {token}", number)
            values.append(value)
        t, x, y, _z, qx, qy, qz, qw = values
        if math.hypot(qx, qy, qz, qw) < 1e-9:
            raise InputError(path, "quaternion qx qy qz qw is zero", number)
        rows.append((t, x, y, float(quaternion_yaw(qx, qy, qz, qw))))
    if not rows:
        raise InputError(path, "no pose in the trajectory file (expected 't x y z qx qy qz qw')")
    poses = np.array(rows, dtype=float)
    return poses[np.argsort(poses[:, 0], kind="stable")]


def read_tum(path: str | Path) -> np.ndarray:
    """(T, 4) rows ``t, x, y, yaw`` of the TUM trajectory file ``path``; see :func:`parse_tum`."""
    return parse_tum(read_text(path), path)


def format_tum(poses: np.ndarray) -> str:
    """TUM text of (T, 4) planar poses ``t, x, y, yaw`` (z = 0, rotation about z)."""
    poses = np.asarray(poses, dtype=float).reshape(-1, 4)
    lines = ["# t x y z qx qy qz qw"]
    for t, x, y, yaw in poses.tolist():
        lines.append(f"{t:.9f} {x!r} {y!r} 0 0 0 {math.sin(yaw / 2)!r} {math.cos(yaw / 2)!r}")
    return "\n".join(lines) + "\n"


def write_tum(path: str | Path, poses: np.ndarray) -> None:
    """Write (T, 4) planar poses ``t, x, y, yaw`` as a TUM trajectory file, atomically."""
    atomic_write_text(path, format_tum(poses))
