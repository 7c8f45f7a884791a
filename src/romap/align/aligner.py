"""``align_log``: raw odometry to corrected poses. Tracking by scan-to-map registration, loop
closures verified by registration, pose-graph optimisation (small_gicp and gtsam)."""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

from romap.align import geometry
from romap.align.consistency import Chain
from romap.align.frontend import Track, TrackingParams, fill_poses, scan_points, track
from romap.align.loops import LoopClosure, LoopParams, find_loops
from romap.align.pose_graph import Edge, GraphParams, optimise
from romap.align.registration import RegistrationParams, step_covariance
from romap.errors import InputError, RomapError
from romap.scan_log import ScanLog


@dataclass(frozen=True)
class AlignParams:
    """Settings of every stage of :func:`align_log` (metres, radians).

    Attributes:
        tracking, tracking_registration: scan-to-map tracking (fine pass only: odometry is a
            good guess between neighbouring scans; 5 cm downsampling: 10 cm costs a quarter
            less CPU but lost 6-30 mm of ATE on drifted aces, docs/alignment.md).
        loops, loop_registration: loop-closure search and verification (coarse and fine pass).
        graph: pose-graph optimisation.
        rounds: search-verify-optimise rounds (later rounds search around optimised poses,
            retry refused pairs and accept closures that confirm the optimised map).
        min_points: a scan with fewer returns is not registered and keeps its odometry motion.
        max_unregistered: share of scans whose registration may fail before alignment is
            declared diverged (an error, not a wrong map).
        loop_sigmas: standard deviation of a loop closure whose Hessian is degenerate; the
            first is also the best determined translation of any other (its Hessian gives the
            rest).
    """

    tracking: TrackingParams = field(default_factory=TrackingParams)
    tracking_registration: RegistrationParams = field(
        default_factory=lambda: RegistrationParams(coarse_iterations=0))
    loops: LoopParams = field(default_factory=LoopParams)
    loop_registration: RegistrationParams = field(
        default_factory=lambda: RegistrationParams(resolution=0.1))
    graph: GraphParams = field(default_factory=GraphParams)
    rounds: int = 2
    min_points: int = 20
    max_unregistered: float = 0.5
    loop_sigmas: tuple[float, float, float] = (0.03, 0.03, 0.008)


@dataclass
class AlignmentResult:
    """What :func:`align_log` produced.

    Attributes:
        log: the aligned log: the same scans and times, corrected laser and robot poses.
        before: (S, 3) laser poses of the input log.
        tracked: (S, 3) laser poses after tracking, before loop closure.
        loops: every loop closure tried; ``accepted`` ones passed registration...
        contradicted: ...indices into ``loops`` of accepted ones the pose graph rejected.
        unregistered: scans whose registration failed (kept their odometry motion).
        warnings: one line each, for the user (what was rejected and why).
    """

    log: ScanLog
    before: np.ndarray
    tracked: np.ndarray
    loops: list[LoopClosure]
    contradicted: list[int]
    unregistered: int
    warnings: list[str]

    @property
    def accepted_loops(self) -> list[LoopClosure]:
        """Loop closures used in the final pose graph."""
        bad = set(self.contradicted)
        return [c for k, c in enumerate(self.loops) if c.accepted and k not in bad]


def _check(log: ScanLog, scans: list[np.ndarray], p: AlignParams) -> list[str]:
    where = log.source or None
    if len(log) == 0:
        raise InputError(where, "the log holds no laser scans: nothing to align")
    if len(log) == 1:
        raise InputError(where, "the log holds one scan: alignment needs at least two")
    if not np.all(np.isfinite(log.laser_poses)):
        raise InputError(where, "some scan poses are not finite numbers")
    counts = np.array([len(s) for s in scans])
    if not np.any(counts >= p.min_points):
        raise InputError(where, f"no scan has {p.min_points} returns within "
                         f"{p.tracking.max_range:g} m (only max-range readings?): nothing to "
                         "register")
    few = int(np.sum(counts < p.min_points))
    if few:
        return [f"{few} of {len(log)} scans have fewer than {p.min_points} returns and keep "
                "their odometry motion"]
    return []


def _sequential_edges(tracked: Track) -> list[Edge]:
    """Edges between consecutive tracked nodes (graph node ``n`` is scan ``nodes[n]``): the
    tracked step with the covariance tracking gave it."""
    steps = geometry.relative(tracked.poses[:-1], tracked.poses[1:])
    return [Edge(k - 1, k, steps[k - 1], np.sqrt(np.diag(tracked.covariances[k])),
                 covariance=tracked.covariances[k]) for k in range(1, len(tracked.poses))]


def _loop_covariance(c: LoopClosure, p: AlignParams) -> np.ndarray:
    """Covariance shaped by the registration's Hessian, its best determined translation at
    ``loop_sigmas[0]`` (the fixed sigmas when the Hessian is degenerate)."""
    covariance = step_covariance(c.information, p.loop_sigmas[0])
    return np.diag(np.asarray(p.loop_sigmas) ** 2) if covariance is None else covariance


def _loop_edges(loops: list[LoopClosure], node_of: dict[int, int], p: AlignParams,
                refused: set[tuple[int, int]]) -> list[tuple[int, Edge]]:
    """Edges of the accepted closures not in ``refused``."""
    return [(k, Edge(node_of[c.i], node_of[c.j], c.pose, np.asarray(p.loop_sigmas), loop=True,
                     covariance=_loop_covariance(c, p)))
            for k, c in enumerate(loops) if c.accepted and (c.i, c.j) not in refused]


def _inconsistent(found: list[LoopClosure], chain: Chain, node_of: dict[int, int],
                  p: AlignParams) -> set[tuple[int, int]]:
    """Accepted closures whose innovation against the tracked chain fails the chi-square test."""
    return {(c.i, c.j) for c in found if c.accepted and chain.chi2(
        node_of[c.i], node_of[c.j], c.pose, _loop_covariance(c, p)) > p.graph.chi2_threshold}


def align_log(log: ScanLog, params: AlignParams | None = None, *,
              progress: bool = False) -> AlignmentResult:
    """Corrected poses for every scan of ``log``; the log's poses are the odometry guess.

    Raises:
        InputError: no scans, one scan, non-finite poses, no scan with enough returns.
        RomapError: registration diverged on too many scans; a missing ``romap[slam]``.
    """
    p = params or AlignParams()
    scans = [scan_points(log, k, p.tracking.max_range) for k in range(len(log))]
    warnings = _check(log, scans, p)
    for k, points in enumerate(scans):
        if len(points) < p.min_points:
            scans[k] = np.zeros((0, 2))
    tracked = track(log, scans, p.tracking, p.tracking_registration, progress=progress)
    failed = int(np.sum(~tracked.registered))
    if failed > p.max_unregistered * len(tracked.nodes):
        msg = (f"{log.source or '<log>'}: registration diverged on {failed} of "
               f"{len(tracked.nodes)} registered scans "
               "(too few points matched the local map): the scans do not overlap enough "
               "to align")
        raise RomapError(msg)
    if failed:
        warnings.append(f"registration failed on {failed} of {len(tracked.nodes)} registered "
                        "scans; they keep their odometry motion")
    if not tracked.has_odometry:
        warnings.append("the log's poses do not move (no odometry): tracked from the scans "
                        "alone with constant velocity")
    odometry = log.laser_poses
    sequential = _sequential_edges(tracked)
    node_of = {int(scan): n for n, scan in enumerate(tracked.nodes)}
    tracked_poses = fill_poses(odometry, tracked.nodes, tracked.poses)
    poses, loops = tracked_poses, []
    contradicted: list[int] = []
    tested: set[tuple[int, int]] = set()
    chain = Chain(tracked.poses, tracked.covariances)
    inconsistent: set[tuple[int, int]] = set()
    for round_ in range(max(1, p.rounds)):
        # Later rounds search around optimised poses: near guesses, no wide search.
        search = p.loops if round_ == 0 else replace(
            p.loops, search_offset=0.0, stride=p.loops.confirm_stride,
            per_query=p.loops.confirm_per_query)
        found = find_loops(scans, poses, tracked.keyframes, search, p.loop_registration,
                           tested=tested, confirm=round_ > 0, progress=progress)
        # Refused pairs are tried again around the optimised poses of the next round.
        tested |= {(c.i, c.j) for c in found if c.accepted}
        retried = {(c.i, c.j) for c in found}
        loops = [c for c in loops if (c.i, c.j) not in retried] + found
        if round_ == 0:  # later rounds only confirm the optimised map
            inconsistent = _inconsistent(found, chain, node_of, p)
        numbered = _loop_edges(loops, node_of, p, inconsistent)
        contradicted = [k for k, c in enumerate(loops) if (c.i, c.j) in inconsistent]
        if not numbered or not found:
            break
        result = optimise(tracked.poses, sequential + [e for _, e in numbered], p.graph)
        poses = fill_poses(odometry, tracked.nodes, result.poses)
        contradicted += [k for (k, _), keep in zip(numbered, result.kept, strict=True)
                         if not keep]
    contradicted.sort()
    if contradicted:
        pairs = ", ".join(f"scans {loops[k].i}-{loops[k].j}" for k in contradicted[:5])
        more = f" and {len(contradicted) - 5} more" if len(contradicted) > 5 else ""
        warnings.append(f"rejected {len(contradicted)} loop closure(s) that contradict the "
                        f"rest of the map: {pairs}{more}")
    mounting = geometry.relative(log.laser_poses, log.robot_poses)
    aligned = replace(log, laser_poses=poses, robot_poses=geometry.compose(poses, mounting))
    return AlignmentResult(aligned, log.laser_poses.copy(), tracked_poses, loops, contradicted,
                           failed, warnings)
