"""Corridor candidates from the robot's trajectory: its long straight runs.

The path is resampled at a fixed arc-length step (which also drops standstill), simplified by
Douglas-Peucker into straight pieces, and the pieces at least ``min_piece_length`` long are grouped
into *runs*: pieces that are near-parallel, close sideways and close along the axis continue the
same corridor (driving a corridor twice, or in two goes around an obstacle, gives one run). Each
run keeps the path points of its pieces, fitted by total least squares, and its extent along the
axis. :mod:`romap.hallways.detect` then checks the walls either side of each run.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class TrajectoryParams:
    """Parameters of straight-run detection (metres, radians).

    Attributes:
        step: arc-length resampling step of the path (m). Default 0.25.
        straightness: Douglas-Peucker tolerance: a straight piece keeps every path point within
            this distance of its chord (m). Default 0.5.
        min_piece_length: shorter straight pieces are ignored (turns, manoeuvres) (m). Default 3.
        join_angle: pieces within this angle may continue one corridor (rad). Default 10 degrees.
        join_offset: ... when their points lie within this of the run's line (m). Default 0.9.
        join_gap: ... and the gap between them along the run is at most this (m). Default 6.
        min_run_length: runs shorter than this along their axis are not corridors (m). Default 8.
    """

    step: float = 0.25
    straightness: float = 0.5
    min_piece_length: float = 3.0
    join_angle: float = float(np.deg2rad(10.0))
    join_offset: float = 0.9
    join_gap: float = 6.0
    min_run_length: float = 8.0


@dataclass
class StraightRun:
    """A straight stretch of the trajectory: its path points and TLS line.

    Attributes:
        points: (K, 2) resampled path points of the run's pieces (m).
        centre: (2,) centroid of the points (m).
        axis: (2,) unit direction of the TLS line, pointing to positive x (or y).
        extent: (u_min, u_max) of the points along ``axis`` from ``centre`` (m).
    """

    points: np.ndarray
    centre: np.ndarray
    axis: np.ndarray
    extent: tuple[float, float]

    @property
    def length(self) -> float:
        """Extent along the axis (m)."""
        return self.extent[1] - self.extent[0]


def resample_path(xy: np.ndarray, step: float) -> np.ndarray:
    """Points every ``step`` metres of arc length along the polyline ``xy`` (K, 2)."""
    xy = np.asarray(xy, dtype=float).reshape(-1, 2)
    xy = xy[np.all(np.isfinite(xy), axis=1)]
    if len(xy) < 2:
        return xy.copy()
    arc = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(xy, axis=0).T))])
    if arc[-1] < step:
        return xy[[0, -1]]
    at = np.arange(0.0, arc[-1] + 1e-9, step)
    keep = np.concatenate([[True], np.diff(arc) > 0])
    return np.stack([np.interp(at, arc[keep], xy[keep, 0]),
                     np.interp(at, arc[keep], xy[keep, 1])], axis=1)


def douglas_peucker(xy: np.ndarray, tolerance: float) -> np.ndarray:
    """Sorted indices of the vertices kept by Douglas-Peucker simplification."""
    n = len(xy)
    if n <= 2:
        return np.arange(n)
    keep = np.zeros(n, dtype=bool)
    keep[[0, n - 1]] = True
    stack = [(0, n - 1)]
    while stack:
        a, b = stack.pop()
        if b - a < 2:
            continue
        chord = xy[b] - xy[a]
        norm = np.hypot(*chord)
        rel = xy[a + 1:b] - xy[a]
        if norm > 1e-12:
            dist = np.abs(rel[:, 0] * chord[1] - rel[:, 1] * chord[0]) / norm
        else:
            dist = np.hypot(rel[:, 0], rel[:, 1])
        k = int(np.argmax(dist))
        if dist[k] > tolerance:
            keep[a + 1 + k] = True
            stack.extend([(a, a + 1 + k), (a + 1 + k, b)])
    return np.flatnonzero(keep)


def tls_line(points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Centroid and unit direction (pointing to positive x, or y) of the TLS line of points."""
    centre = points.mean(axis=0)
    d = points - centre
    cov = d.T @ d
    theta = 0.5 * np.arctan2(2.0 * cov[0, 1], cov[0, 0] - cov[1, 1])
    axis = np.array([np.cos(theta), np.sin(theta)])
    if axis[0] < -1e-12 or (abs(axis[0]) <= 1e-12 and axis[1] < 0):
        axis = -axis
    return centre, axis


def make_run(points: np.ndarray) -> StraightRun:
    """The run of path points (K, 2): their TLS line and extent."""
    centre, axis = tls_line(points)
    u = (points - centre) @ axis
    return StraightRun(points, centre, axis, (float(u.min()), float(u.max())))


def _continues(run: StraightRun, piece: np.ndarray, p: TrajectoryParams) -> bool:
    """Whether the path points ``piece`` continue the corridor of ``run``."""
    _, direction = tls_line(piece)
    if abs(float(direction @ run.axis)) < np.cos(p.join_angle):
        return False
    normal = np.array([-run.axis[1], run.axis[0]])
    rel = piece - run.centre
    if np.max(np.abs(rel @ normal)) > p.join_offset:
        return False
    u = rel @ run.axis
    gap = max(float(u.min()) - run.extent[1], run.extent[0] - float(u.max()))
    return gap <= p.join_gap


def straight_pieces(xy: np.ndarray, params: TrajectoryParams | None = None) -> list[np.ndarray]:
    """The resampled path points of every straight piece at least ``min_piece_length`` long."""
    p = params or TrajectoryParams()
    path = resample_path(xy, p.step)
    if len(path) < 2:
        return []
    vertices = douglas_peucker(path, p.straightness)
    pieces = []
    for a, b in itertools.pairwise(vertices):
        if np.hypot(*(path[b] - path[a])) >= p.min_piece_length:
            pieces.append(path[a:b + 1])
    return pieces


def straight_runs(xy: np.ndarray, params: TrajectoryParams | None = None) -> list[StraightRun]:
    """Corridor candidates of a trajectory ``xy`` (K, 2), longest first (see module docstring).

    Pieces are taken longest first; each joins the first run it continues, otherwise it starts
    a new one. Runs are refitted after every join and repeated until no two runs continue each
    other.
    """
    p = params or TrajectoryParams()
    return group_pieces(straight_pieces(xy, p), p)


def group_pieces(pieces: list[np.ndarray], p: TrajectoryParams) -> list[StraightRun]:
    """Straight pieces (of one path or of several) grouped into runs, longest first, as
    :func:`straight_runs` does."""
    pieces = sorted(pieces, key=len, reverse=True)
    runs: list[StraightRun] = []
    for piece in pieces:
        for k, run in enumerate(runs):
            if _continues(run, piece, p):
                runs[k] = make_run(np.concatenate([run.points, piece]))
                break
        else:
            runs.append(make_run(piece))
    merged = True
    while merged:
        merged = False
        for i in range(len(runs)):
            for j in range(i + 1, len(runs)):
                if _continues(runs[i], runs[j].points, p):
                    runs[i] = make_run(np.concatenate([runs[i].points, runs[j].points]))
                    del runs[j]
                    merged = True
                    break
            if merged:
                break
    runs = [r for r in runs if r.length >= p.min_run_length]
    return sorted(runs, key=lambda r: r.length, reverse=True)
