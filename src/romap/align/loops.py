"""Loop closures: pairs of keyframes near in space and far apart in travel, verified by
registering the submaps around them (:func:`find_loops`)."""

from __future__ import annotations

import itertools
import sys
from dataclasses import dataclass, field, replace

import numpy as np
from scipy.spatial import cKDTree
from tqdm import tqdm

from romap.align import geometry
from romap.align.registration import (
    Cloud,
    Registration,
    RegistrationParams,
    fitness,
    prepare,
    register,
)


@dataclass(frozen=True)
class LoopParams:
    """Loop-closure search and verification (metres, radians).

    Attributes:
        min_travel: two keyframes are a candidate only when the robot travelled at least this
            far between them (far apart in time).
        radius: search radius around a keyframe...
        radius_per_metre: ...growing by this for every metre travelled in between (drift)...
        max_radius: ...up to this.
        stride: one query keyframe every this many metres travelled.
        per_query: at most this many candidates per query keyframe (the nearest visits).
        submap: keyframes on either side of a candidate whose points form its submap.
        min_fitness: share of source points within the inlier distance for a closure.
        max_rmse: root mean square distance of those inliers for a closure.
        search_offset: when the guess fails, also start from the 8 guesses this far off in x
            and y (drift moves a revisit by metres, beyond the coarse pass's reach); 0: never.
        confirm_fitness: in a search around optimised poses (``confirm=True``), a closure with
            this lower fitness (and ``max_rmse``) is accepted too when it confirms the optimised
            map: it moves the scan at most ``confirm_distance`` and ``confirm_angle`` from
            where the optimised poses put it. Partial overlap (a revisit from another side)
            lowers fitness; agreement with a map already closed by strict closures is what a
            wrong match rarely has.
        wide_starts: of those 8 guesses, the coarse pass runs from this many, the ones with
            the most source points within ``prescreen_distance`` of the target (one
            nearest-neighbour query each, far cheaper than a coarse pass); 8: from all.
        prescreen_distance: see ``wide_starts``.
        confirm_stride: query spacing of a search around optimised poses...
        confirm_per_query: ...and its candidates per query (such a search verifies each pair
            from one near guess, without the wide search, so it costs far less per pair).
    """

    min_travel: float = 10.0
    radius: float = 2.0
    radius_per_metre: float = 0.03
    max_radius: float = 8.0
    stride: float = 3.0
    per_query: int = 1
    submap: int = 4
    min_fitness: float = 0.5
    max_rmse: float = 0.05
    search_offset: float = 1.0
    confirm_fitness: float = 0.3
    confirm_distance: float = 0.2
    confirm_angle: float = 0.03
    wide_starts: int = 8
    prescreen_distance: float = 0.5
    confirm_stride: float = 3.0
    confirm_per_query: int = 1


@dataclass(frozen=True)
class LoopClosure:
    """A verified (or refused) closure: ``pose`` of keyframe scan ``j`` in the frame of scan
    ``i`` (``i`` earlier), with the fitness of its registration and its (3, 3) planar
    information (GICP's Hessian, see :class:`~romap.align.registration.Registration`)."""

    i: int
    j: int
    pose: np.ndarray
    fitness: float
    rmse: float
    accepted: bool
    information: np.ndarray = field(default_factory=lambda: np.zeros((3, 3)))


def travelled(poses: np.ndarray) -> np.ndarray:
    """(S,) distance travelled from the first pose, metres."""
    steps = np.hypot(*np.diff(poses[:, :2], axis=0).T) if len(poses) > 1 else np.zeros(0)
    return np.concatenate([[0.0], np.cumsum(steps)])


def candidates(poses: np.ndarray, keyframes: list[int], params: LoopParams,
               tested: set[tuple[int, int]] | None = None) -> list[tuple[int, int]]:
    """Keyframe pairs ``(i, j)``, ``i < j``, to verify: near in space, far apart in travel."""
    p = params
    kf = np.asarray(keyframes, dtype=int)
    if len(kf) < 2:
        return []
    dist = travelled(poses)[kf]
    tree = cKDTree(poses[kf, :2])
    pairs: list[tuple[int, int]] = []
    next_query = 0.0
    for b in range(len(kf)):
        if dist[b] < next_query:
            continue
        near = tree.query_ball_point(poses[kf[b], :2], p.max_radius)
        found: list[tuple[float, int]] = []
        for a in near:
            gap = dist[b] - dist[a]
            if gap < p.min_travel:
                continue
            reach = min(p.max_radius, p.radius + p.radius_per_metre * gap)
            d = float(np.hypot(*(poses[kf[a], :2] - poses[kf[b], :2])))
            if d <= reach:
                found.append((d, a))
        chosen: list[int] = []
        for _, a in sorted(found):
            # One candidate per earlier visit: skip keyframes of a visit already chosen.
            if all(abs(dist[a] - dist[c]) >= p.min_travel for c in chosen):
                chosen.append(a)
            if len(chosen) == p.per_query:
                break
        new = [(int(kf[a]), int(kf[b])) for a in chosen
               if tested is None or (int(kf[a]), int(kf[b])) not in tested]
        pairs += new
        if chosen:
            next_query = dist[b] + p.stride
    return pairs


def submap(scans: list[np.ndarray], poses: np.ndarray, keyframes: list[int], centre: int,
           half: int) -> np.ndarray:
    """Points of the keyframes around scan ``centre`` (``half`` either side), in its frame."""
    at = keyframes.index(centre)
    chosen = keyframes[max(0, at - half): at + half + 1]
    local = geometry.relative(poses[centre], poses[chosen])
    return np.concatenate([geometry.transform(pose, scans[k])
                           for pose, k in zip(local, chosen, strict=True)])


def verify(target: Cloud, source: Cloud, guess: np.ndarray, params: LoopParams,
           registration: RegistrationParams) -> Registration:
    """Register ``source`` onto ``target`` from ``guess``; when that fails, the coarse pass alone
    from 8 guesses around it, and the fine pass from the best of all. The registration of best
    fitness."""
    p = params
    best = register(target, source, guess, registration)
    if (best.fitness >= p.min_fitness and best.rmse <= p.max_rmse) or p.search_offset <= 0:
        return best
    coarse = replace(registration, max_iterations=0)
    steps = (-p.search_offset, 0.0, p.search_offset)
    offsets = [geometry.compose(guess, np.array([dx, dy, 0.0]))[0]
               for dx, dy in itertools.product(steps, steps) if not dx == dy == 0.0]
    if p.wide_starts < len(offsets):
        overlap = [fitness(target, source, o, p.prescreen_distance)[0] for o in offsets]
        keep = sorted(np.argsort(overlap, kind="stable")[::-1][:max(1, p.wide_starts)])
        offsets = [offsets[k] for k in keep]
    start, start_fitness = None, best.fitness
    for offset in offsets:
        result = register(target, source, offset, coarse)
        if result.fitness > start_fitness:
            start, start_fitness = result.pose, result.fitness
    if start is None:
        return best
    fine = register(target, source, start, replace(registration, coarse_iterations=0))
    return fine if fine.fitness > best.fitness else best


def _accepted(found: Registration, guess: np.ndarray, p: LoopParams, confirm: bool) -> bool:
    if found.rmse > p.max_rmse:
        return False
    if found.fitness >= p.min_fitness:
        return True
    moved = geometry.relative(guess, found.pose)[0]
    return bool(confirm and found.fitness >= p.confirm_fitness
                and np.hypot(moved[0], moved[1]) <= p.confirm_distance
                and abs(moved[2]) <= p.confirm_angle)


def find_loops(scans: list[np.ndarray], poses: np.ndarray, keyframes: list[int],
               params: LoopParams | None = None, registration: RegistrationParams | None = None,
               *, tested: set[tuple[int, int]] | None = None, confirm: bool = False,
               progress: bool = False) -> list[LoopClosure]:
    """Verify the loop candidates of keyframe poses (those not in ``tested``); accepted and
    refused closures. ``confirm``: the poses are optimised, closures confirming them need
    less fitness (see :class:`LoopParams`)."""
    p = params or LoopParams()
    reg = registration or RegistrationParams()
    pairs = candidates(poses, keyframes, p, tested)
    clouds: dict[int, Cloud] = {}

    def cloud(k: int) -> Cloud:
        if k not in clouds:
            clouds[k] = prepare(submap(scans, poses, keyframes, k, p.submap), reg)
        return clouds[k]

    closures = []
    for i, j in tqdm(pairs, desc="verifying loop closures", unit="pair", disable=not progress,
                     file=sys.stderr):
        guess = geometry.relative(poses[i], poses[j])[0]
        found = verify(cloud(i), cloud(j), guess, p, reg)
        ok = _accepted(found, guess, p, confirm)
        closures.append(LoopClosure(i, j, found.pose, found.fitness, found.rmse, ok,
                                    found.information))
    return closures
