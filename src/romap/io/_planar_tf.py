"""Planar poses ``(x, y, theta)``: composition, interpolation in time, and a tf-style frame tree.

Everything is projected onto the ground plane (z, roll and pitch dropped): exact for robots
whose frames only rotate about the vertical axis, which is what 2-D laser mapping assumes.
"""

from __future__ import annotations

import numpy as np


def wrap(angle: np.ndarray) -> np.ndarray:
    """Angles wrapped to [-pi, pi)."""
    return (np.asarray(angle) + np.pi) % (2 * np.pi) - np.pi


def compose(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """(N, 3) poses ``a * b``: pose ``b`` given in frame ``a``, expressed in ``a``'s parent."""
    a, b = np.atleast_2d(a), np.atleast_2d(b)
    c, s = np.cos(a[:, 2]), np.sin(a[:, 2])
    return np.stack([a[:, 0] + c * b[:, 0] - s * b[:, 1], a[:, 1] + s * b[:, 0] + c * b[:, 1],
                     wrap(a[:, 2] + b[:, 2])], axis=1)


def interpolate_poses(samples: np.ndarray, times: np.ndarray) -> np.ndarray:
    """(S, 3) poses at ``times`` from (T, 4) samples ``t, x, y, theta``, linear in x, y and the
    unwrapped heading; times before the first / after the last sample take that sample."""
    order = np.argsort(samples[:, 0], kind="stable")
    t, x, y, th = samples[order].T
    heading = wrap(np.interp(times, t, np.unwrap(th)))
    return np.stack([np.interp(times, t, x), np.interp(times, t, y), heading], axis=1)


def time_span(samples: np.ndarray) -> tuple[float, float]:
    """``(first, last)`` time of (T, 4) samples ``t, x, y, theta``."""
    return float(np.min(samples[:, 0])), float(np.max(samples[:, 0]))


def within(span: tuple[float, float], times: np.ndarray) -> np.ndarray:
    """Mask of ``times`` inside the closed interval ``span`` (where poses are interpolated, not
    held at the first/last sample)."""
    times = np.asarray(times, float)
    return (times >= span[0]) & (times <= span[1])


class FrameTree:
    """Transforms between named frames: static ones and time series, each child one parent."""

    def __init__(self) -> None:
        self.parent: dict[str, str] = {}
        self._static: dict[str, tuple[float, float, float]] = {}
        self._samples: dict[str, list[tuple[float, float, float, float]]] = {}
        self._arrays: dict[str, np.ndarray] = {}

    def add(self, parent: str, child: str, time: float, pose: tuple[float, float, float], *,
            static: bool = False) -> None:
        """Record ``child``'s pose in ``parent`` at ``time`` seconds (or for all times).

        Raises:
            ValueError: ``child`` already has another parent, or ``parent == child``.
        """
        if parent == child:
            raise ValueError(f"frame {child!r} cannot be its own parent")
        known = self.parent.setdefault(child, parent)
        if known != parent:
            raise ValueError(f"frame {child!r} has two parents, {known!r} and {parent!r}")
        if static:
            self._static[child] = pose
        else:
            self._samples.setdefault(child, []).append((time, *pose))
            self._arrays.pop(child, None)

    def __contains__(self, frame: str) -> bool:
        return frame in self.parent or frame in self.parent.values()

    def chain(self, frame: str) -> list[str]:
        """``[frame, its parent, ..., root]``."""
        out = [frame]
        while out[-1] in self.parent:
            out.append(self.parent[out[-1]])
            if len(out) > len(self.parent) + 1:
                raise ValueError(f"the frames above {frame!r} form a cycle")
        return out

    def edge(self, child: str, times: np.ndarray) -> np.ndarray:
        """(S, 3) pose of ``child`` in its parent at ``times`` (static transforms win)."""
        if child in self._static:
            return np.tile(np.array(self._static[child], dtype=float), (len(times), 1))
        if child not in self._arrays:
            self._arrays[child] = np.array(self._samples[child], dtype=float)
        return interpolate_poses(self._arrays[child], times)

    def lookup(self, ancestor: str, frame: str, times: np.ndarray) -> np.ndarray:
        """(S, 3) pose of ``frame`` in ``ancestor`` at ``times``.

        Raises:
            ValueError: ``ancestor`` is not above ``frame`` in the tree.
        """
        path = self.chain(frame)
        if ancestor not in path:
            raise ValueError(f"frame {ancestor!r} is not above {frame!r} ({' -> '.join(path)})")
        pose = np.zeros((len(times), 3))
        for child in path[: path.index(ancestor)]:
            pose = compose(self.edge(child, times), pose)
        return pose

    def time_span(self, frames: list[str]) -> tuple[float, float]:
        """Times at which every moving transform with a child in ``frames`` has samples on
        both sides: the latest first sample to the earliest last one (all times if none moves)."""
        spans = [time_span(np.array(self._samples[f], dtype=float)) for f in frames
                 if f in self._samples and f not in self._static]
        if not spans:
            return -np.inf, np.inf
        return max(lo for lo, _ in spans), min(hi for _, hi in spans)

    def has_dynamic(self, frames: list[str]) -> bool:
        """Whether any of ``frames`` (as children) moves over time."""
        return any(f in self._samples and f not in self._static for f in frames)
