"""Pose-graph optimisation with gtsam (Pose2 factor graph, Levenberg-Marquardt): the scan
poses that best agree with the tracked motions and the verified loop closures.

After optimising, a loop closure whose residual is implausible (chi-square test on its
whitened error) contradicts the rest: the worst such closure is rejected and the graph optimised
again without it, until every closure left passes. Loop closures may also get a Cauchy robust
kernel (``robust_scale`` > 0); it is off by default because, starting from a drifted track,
every true closure begins far out in the kernel's tail and would hardly pull.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from romap.align._backend import require


@dataclass(frozen=True)
class Edge:
    """A measured pose of node ``j`` in the frame of node ``i`` with standard deviations
    ``sigmas`` (metres, metres, radians), or a full (3, 3) ``covariance`` (which then wins);
    ``loop`` marks a loop closure."""

    i: int
    j: int
    pose: np.ndarray
    sigmas: np.ndarray
    loop: bool = False
    covariance: np.ndarray | None = None

    def whiten(self, error: np.ndarray) -> np.ndarray:
        """``error`` in units of standard deviations (its square norm is chi-square)."""
        error = np.asarray(error, dtype=float)
        if self.covariance is None:
            return error / self.sigmas
        return np.linalg.solve(np.linalg.cholesky(self.covariance), error)

    def noise(self, gtsam: object) -> object:
        """The gtsam noise model of the edge."""
        if self.covariance is None:
            return gtsam.noiseModel.Diagonal.Sigmas(np.asarray(self.sigmas, dtype=float))
        return gtsam.noiseModel.Gaussian.Covariance(np.asarray(self.covariance, dtype=float))


@dataclass(frozen=True)
class GraphParams:
    """Optimiser settings.

    Attributes:
        robust_scale: Cauchy kernel scale for loop closures, in standard deviations (0: none).
        chi2_threshold: a loop closure whose squared whitened error exceeds this after
            optimising is rejected (16.27: the 99.9% quantile of chi-square with 3 d.o.f.).
        max_rounds: optimise / reject rounds.
        max_iterations: Levenberg-Marquardt iterations per optimisation.
    """

    robust_scale: float = 0.0
    chi2_threshold: float = 16.27
    max_rounds: int = 20
    max_iterations: int = 100


@dataclass
class GraphResult:
    """Optimised poses, and which of the given loop edges were kept (by index into the
    loop edges in the order given)."""

    poses: np.ndarray
    kept: np.ndarray
    chi2: np.ndarray


def _optimise(gtsam: object, edges: list[Edge], initial: np.ndarray, prior: np.ndarray,
              p: GraphParams) -> tuple[np.ndarray, list[object]]:
    graph = gtsam.NonlinearFactorGraph()
    tight = gtsam.noiseModel.Diagonal.Sigmas(np.array([1e-6, 1e-6, 1e-8]))
    graph.add(gtsam.PriorFactorPose2(0, gtsam.Pose2(*prior), tight))
    factors = []
    for e in edges:
        noise = e.noise(gtsam)
        if e.loop and p.robust_scale > 0:
            kernel = gtsam.noiseModel.mEstimator.Cauchy.Create(p.robust_scale)
            noise = gtsam.noiseModel.Robust.Create(kernel, noise)
        factor = gtsam.BetweenFactorPose2(e.i, e.j, gtsam.Pose2(*e.pose), noise)
        graph.add(factor)
        factors.append(factor)
    values = gtsam.Values()
    for k, pose in enumerate(initial):
        values.insert(k, gtsam.Pose2(*pose))
    params = gtsam.LevenbergMarquardtParams()
    params.setMaxIterations(p.max_iterations)
    result = gtsam.LevenbergMarquardtOptimizer(graph, values, params).optimize()
    poses = np.array([[result.atPose2(k).x(), result.atPose2(k).y(), result.atPose2(k).theta()]
                      for k in range(len(initial))])
    return poses, [f.unwhitenedError(result) for f in factors]


def optimise(initial: np.ndarray, edges: list[Edge], params: GraphParams | None = None
             ) -> GraphResult:
    """Optimise the graph of ``len(initial)`` poses (node 0 held at its initial pose) and
    ``edges``; loop edges failing the chi-square test are dropped round by round."""
    gtsam = require("gtsam")
    p = params or GraphParams()
    initial = np.asarray(initial, dtype=float).reshape(-1, 3)
    loops = [k for k, e in enumerate(edges) if e.loop]
    kept = np.ones(len(loops), dtype=bool)
    chi2 = np.zeros(len(loops))
    poses = initial
    for _ in range(max(1, p.max_rounds)):
        active = [e for k, e in enumerate(edges) if not e.loop or kept[loops.index(k)]]
        poses, errors = _optimise(gtsam, active, initial, initial[0], p)
        by_edge = dict(zip([id(e) for e in active], errors, strict=True))
        for n, k in enumerate(loops):
            if kept[n]:
                err = edges[k].whiten(by_edge[id(edges[k])])
                chi2[n] = float(err @ err)
        worst = np.flatnonzero(kept & (chi2 > p.chi2_threshold))
        if len(worst) == 0:
            break
        # Drop the worst offender only: one wrong closure can make good ones look bad.
        kept[worst[np.argmax(chi2[worst])]] = False
    else:
        active = [e for k, e in enumerate(edges) if not e.loop or kept[loops.index(k)]]
        poses, _ = _optimise(gtsam, active, initial, initial[0], p)
    return GraphResult(poses, kept, chi2)
