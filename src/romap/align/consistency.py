"""Does a loop closure agree with the tracked chain? The chi-square test of its innovation: the
closure's measured pose against the pose the tracked steps predict, with the uncertainty those
steps accumulate between its two ends.

A pose graph cannot find a wrong closure that nothing else contradicts: it bends the chain to fit
it and the closure's own residual ends small. Tested against the chain before optimisation, a
closure 20 degrees off is many standard deviations away.
"""

from __future__ import annotations

import numpy as np

from romap.align import geometry


def adjoint(pose: np.ndarray) -> np.ndarray:
    """(3, 3) adjoint of a planar pose: moves a right perturbation ``(vx, vy, w)`` of the pose to
    the same perturbation applied on the left (in the world frame)."""
    x, y, th = np.asarray(pose, dtype=float).reshape(3)
    c, s = np.cos(th), np.sin(th)
    return np.array([[c, -s, y], [s, c, -x], [0.0, 0.0, 1.0]])


class Chain:
    """The tracked chain: node poses and the covariance of each step (``covariances[n]``: the
    step from node ``n - 1`` to ``n``, in the frame of node ``n``; ``[0]`` unused)."""

    def __init__(self, poses: np.ndarray, covariances: np.ndarray) -> None:
        self.poses = np.asarray(poses, dtype=float).reshape(-1, 3)
        spread = np.zeros((len(self.poses), 3, 3))
        for n in range(1, len(self.poses)):
            ad = adjoint(self.poses[n])
            spread[n] = ad @ covariances[n] @ ad.T
        # World-frame covariance that the steps up to node n add, summed: any span by difference.
        self.prefix = np.cumsum(spread, axis=0)

    def relative_covariance(self, i: int, j: int) -> np.ndarray:
        """Covariance of node ``j``'s pose relative to node ``i`` (``i < j``), in ``j``'s frame."""
        inverse = np.linalg.inv(adjoint(self.poses[j]))
        return inverse @ (self.prefix[j] - self.prefix[i]) @ inverse.T

    def chi2(self, i: int, j: int, measured: np.ndarray, covariance: np.ndarray) -> float:
        """Squared Mahalanobis distance between the closure ``measured`` (node ``j`` in the frame
        of node ``i``, with ``covariance`` in ``j``'s frame) and the chain's prediction."""
        predicted = geometry.relative(self.poses[i], self.poses[j])[0]
        error = geometry.relative(measured, predicted)[0]
        total = self.relative_covariance(i, j) + covariance
        return float(error @ np.linalg.solve(total, error))
