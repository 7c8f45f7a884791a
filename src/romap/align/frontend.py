"""Scan-to-map tracking: every scan registered onto a local map of the latest keyframes, with
the log's odometry (or, without odometry, constant velocity) as the initial guess."""

from __future__ import annotations

import math
import sys
from dataclasses import dataclass, field, replace

import numpy as np
from tqdm import tqdm

from romap.align import geometry
from romap.align.odometry import OdometryNoise, fuse
from romap.align.registration import (
    Registration,
    RegistrationParams,
    prepare,
    register,
    step_covariance,
)
from romap.scan_log import ScanLog


@dataclass(frozen=True)
class TrackingParams:
    """Tracking settings (metres, radians).

    Attributes:
        max_range: returns farther than this are not registered (far returns are sparse).
        window: keyframes whose points make the local map.
        keyframe_distance: a scan this far from the last keyframe becomes a keyframe...
        keyframe_angle: ...and so does one turned this much.
        min_fitness: a registration with fewer inliers (share of points) is rejected.
        max_correction: a registration moving the scan farther than this from the odometry
            guess is rejected as diverged...
        max_correction_angle: ...and so is one turning it more than this.
        min_motion: only scans after the odometry moved this far since the last registered
            scan are registered (the others follow the odometry between them)...
        min_turn: ...or turned this much.
        registration_sigma: standard deviation of the best determined translation of a
            registered step; the other directions follow the shape of GICP's Hessian.
        odometry: the noise of an odometry step, fused with each registration (and alone for
            scans whose registration was rejected).
        retry_fitness: a registration with less fitness is tried again with a coarse pass
            first (``retry_iterations`` iterations at the registration's ``coarse_distance``),
            which reaches an odometry guess several degrees off (a wheel slip); the better
            fit is kept.
        lost_sigmas: of a step neither registered nor measured by odometry (constant-velocity
            guess), per metre of the step and at least a tenth of that.
    """

    max_range: float = 30.0
    window: int = 10
    keyframe_distance: float = 0.5
    keyframe_angle: float = 0.25
    min_fitness: float = 0.3
    max_correction: float = 1.0
    max_correction_angle: float = 0.35
    min_motion: float = 0.2
    min_turn: float = 0.1
    registration_sigma: float = 0.02
    odometry: OdometryNoise = field(default_factory=OdometryNoise)
    retry_fitness: float = 0.5
    retry_iterations: int = 8
    lost_sigmas: tuple[float, float, float] = (0.2, 0.2, 0.1)


@dataclass
class Track:
    """What :func:`track` found: laser poses of the scans it registered, how each was obtained.

    ``nodes`` are the indices of the registered scans (see ``min_motion``), ``poses`` their
    laser poses; ``registered[n]`` is False where registration was rejected and the guess kept;
    ``keyframes`` are the scan indices that made local maps; ``has_odometry`` tells whether the
    log's poses moved (otherwise guesses are constant velocity). ``covariances[n]`` is the
    (3, 3) covariance of the step from node ``n - 1`` to node ``n`` in the frame of node ``n``
    (``covariances[0]`` unused).
    """

    nodes: np.ndarray
    poses: np.ndarray
    registered: np.ndarray
    fitness: np.ndarray
    covariances: np.ndarray
    keyframes: list[int] = field(default_factory=list)
    has_odometry: bool = True


def scan_points(log: ScanLog, index: int, max_range: float) -> np.ndarray:
    """(K, 2) returns of scan ``index`` in the laser frame, at most ``max_range`` away."""
    r, a = log.scan_ranges(index), log.scan_angles(index)
    ok = np.isfinite(r) & np.isfinite(a) & (r <= max_range)
    return np.column_stack([r[ok] * np.cos(a[ok]), r[ok] * np.sin(a[ok])])


def has_motion(poses: np.ndarray) -> bool:
    """Whether poses change at all (a log "without odometry" repeats one pose)."""
    return bool(len(poses) > 1 and np.ptp(poses, axis=0).max() > 1e-9)


def select_nodes(odometry: np.ndarray, params: TrackingParams) -> np.ndarray:
    """Indices of the scans to register: the first, each one after the odometry moved
    ``min_motion`` or turned ``min_turn`` since the last chosen, and the last; every scan
    without odometry."""
    n = len(odometry)
    if not has_motion(odometry):
        return np.arange(n)
    chosen = [0]
    xs, ys, headings = (odometry[:, i].tolist() for i in range(3))
    for k in range(1, n):  # plain floats: one numpy call per scan costs more than the test
        c = chosen[-1]
        turn = abs((headings[k] - headings[c] + math.pi) % (2 * math.pi) - math.pi)
        if math.hypot(xs[k] - xs[c], ys[k] - ys[c]) >= params.min_motion or \
                turn >= params.min_turn:
            chosen.append(k)
    if chosen[-1] != n - 1:
        chosen.append(n - 1)
    return np.array(chosen)


def fill_poses(odometry: np.ndarray, nodes: np.ndarray, poses: np.ndarray) -> np.ndarray:
    """(S, 3) poses of every scan from the corrected poses of ``nodes``: each scan follows the
    odometry from its nodes, with the correction (corrected pose times inverse odometry)
    interpolated linearly between the nodes before and after it."""
    correction = geometry.compose(poses, geometry.inverse(odometry[nodes]))
    if len(nodes) == 1:
        return geometry.compose(correction[0], odometry)
    index = np.arange(len(odometry))
    unwrapped = np.unwrap(correction[:, 2])
    after = np.clip(np.searchsorted(nodes, index), 1, len(nodes) - 1)
    before = after - 1
    span = (nodes[after] - nodes[before]).astype(float)
    w = np.clip((index - nodes[before]) / np.where(span > 0, span, 1.0), 0.0, 1.0)
    from_before = geometry.compose(correction[before], odometry)
    from_after = geometry.compose(correction[after], odometry)
    xy = (1 - w)[:, None] * from_before[:, :2] + w[:, None] * from_after[:, :2]
    heading = (1 - w) * unwrapped[before] + w * unwrapped[after] + odometry[:, 2]
    return np.column_stack([xy, geometry.wrap(heading)])


def _accept(result: Registration, guess: np.ndarray, p: TrackingParams) -> bool:
    step = geometry.relative(guess, result.pose)[0]
    return bool(result.fitness >= p.min_fitness and np.hypot(step[0], step[1]) <= p.max_correction
                and abs(step[2]) <= p.max_correction_angle)


def _step(result: Registration, guess: np.ndarray, step: np.ndarray, moving: bool,
          p: TrackingParams) -> tuple[np.ndarray, np.ndarray, bool]:
    """Pose, step covariance and whether registered, for one scan: the registration fused with
    the odometry step (or alone without odometry); the guess when registration is rejected."""
    covariance = (step_covariance(result.information, p.registration_sigma)
                  if _accept(result, guess, p) else None)
    odometry = p.odometry.covariance(step) if moving else None
    if covariance is None:
        if odometry is None:
            sigmas = np.asarray(p.lost_sigmas) * max(0.1, float(np.hypot(step[0], step[1])))
            odometry = np.diag(sigmas ** 2)
        return guess, odometry, False
    if odometry is None:
        return result.pose, covariance, True
    pose, covariance = fuse(guess, odometry, result.pose, covariance)
    return pose, covariance, True


def track(log: ScanLog, scans: list[np.ndarray], params: TrackingParams | None = None,
          registration: RegistrationParams | None = None, *, progress: bool = False) -> Track:
    """Laser poses of every scan of ``log`` (points ``scans`` in the laser frame), the first
    pose kept where the log puts it."""
    p = params or TrackingParams()
    registration = registration or RegistrationParams(coarse_iterations=0)
    odometry = log.laser_poses
    moving = has_motion(odometry)
    nodes = select_nodes(odometry, p)
    n = len(nodes)
    poses = np.zeros((n, 3))
    poses[0] = odometry[0]
    registered = np.zeros(n, dtype=bool)
    registered[0] = True
    fitness = np.zeros(n)
    fitness[0] = 1.0
    covariances = np.tile(np.eye(3), (n, 1, 1))
    keyframes = [0]
    # World points of each keyframe, laid once: a keyframe's pose never changes in tracking.
    laid = {0: geometry.transform(poses[0], scans[nodes[0]])}
    target = prepare(laid[0], registration)
    velocity = np.zeros(3)
    for k in tqdm(range(1, n), desc="registering scans", unit="scan", disable=not progress,
                  file=sys.stderr, initial=1, total=n):
        a, b = nodes[k - 1], nodes[k]
        step = geometry.relative(odometry[a], odometry[b])[0] if moving else velocity
        guess = geometry.compose(poses[k - 1], step)[0]
        source = prepare(scans[b], registration)
        result = register(target, source, guess, registration)
        if result.fitness < p.retry_fitness:
            wide = register(target, source, guess,
                            replace(registration, coarse_iterations=p.retry_iterations))
            result = wide if wide.fitness > result.fitness else result
        fitness[k] = result.fitness
        poses[k], covariances[k], registered[k] = _step(result, guess, step, moving, p)
        velocity = geometry.relative(poses[k - 1], poses[k])[0]
        last = geometry.relative(poses[keyframes[-1]], poses[k])[0]
        if np.hypot(last[0], last[1]) >= p.keyframe_distance or abs(last[2]) >= p.keyframe_angle:
            keyframes.append(k)
            laid[k] = geometry.transform(poses[k], scans[nodes[k]])
            if len(keyframes) > p.window:
                laid.pop(keyframes[-p.window - 1], None)
            target = prepare(np.concatenate([laid[i] for i in keyframes[-p.window:]]),
                             registration)
    return Track(nodes, poses, registered, fitness, covariances,
                 [int(nodes[i]) for i in keyframes], moving)
