"""Maximum pseudo-likelihood weights: exact, cheap, and a strong start for MCMC learning.

Minimises ``Σ_maps Σ_k -log p(y_k | y_-k, x, w) + |w|² / (2 σ²)`` over ``w`` with L-BFGS-B. Each
conditional uses the true labels of the other segments; its three local feature vectors
(:meth:`RomapModel.conditional_local`) are computed once, so every objective evaluation is one
tensor contraction. The objective is convex; its gradient is
``Σ_k (E_{p(y_k|·)}[f_k] - f_k(y_k)) + w / σ²``. Weights of log-likelihood features are
bounded below by 0 (:meth:`RomapModel.weight_bounds`).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from romap.model.model import RomapModel, training_views
from romap.segment_map import SegmentMap

#: Default standard deviation of the Gaussian prior on each weight.
DEFAULT_SIGMA = 3.0


@dataclass
class PseudoLikelihoodData:
    """Stacked conditional local features ``(K, 3, F)`` and true labels ``(K,)``."""

    local: np.ndarray
    truth: np.ndarray

    @classmethod
    def from_maps(cls, model: RomapModel, maps: Sequence[SegmentMap]) -> PseudoLikelihoodData:
        """Conditional features of every segment of every map (true labels elsewhere)."""
        blocks, truth = [], []
        for view in training_views(maps):
            blocks.append(model.all_conditional_local(view))
            truth.append(view.labels)
        return cls(np.concatenate(blocks) if blocks else np.zeros((0, 3, model.n_features)),
                   np.concatenate(truth) if truth else np.zeros(0, dtype=np.int64))


def objective(w: np.ndarray, data: PseudoLikelihoodData, sigma: float = DEFAULT_SIGMA
              ) -> tuple[float, np.ndarray]:
    """Negative log pseudo-likelihood plus the prior, and its gradient."""
    from scipy.special import logsumexp  # noqa: PLC0415  (1 s to import; fitting only)

    # Shift each segment's rows by its true row: differences only, well scaled.
    rows = np.arange(len(data.truth))
    diff = data.local - data.local[rows, data.truth][:, None, :]
    e = diff @ w
    lse = logsumexp(e, axis=1)
    p = np.exp(e - lse[:, None])
    value = float(lse.sum()) + float(w @ w) / (2 * sigma**2)
    grad = np.einsum("kl,klf->f", p, diff) + w / sigma**2
    return value, grad


def fit_pseudo_likelihood(model: RomapModel, maps: Sequence[SegmentMap], *,
                          sigma: float = DEFAULT_SIGMA, w0: np.ndarray | None = None,
                          max_iter: int = 500) -> np.ndarray:
    """Weights maximising the penalised pseudo-likelihood of ``maps`` (sub-models must be fitted).

    Args:
        model: templates with fitted sub-models; its weights are not changed.
        maps: training maps with true labels.
        sigma: prior standard deviation of each weight (default 3.0).
        w0: starting point (default: ``model.initial_weights()``).
        max_iter: L-BFGS-B iteration limit.
    """
    data = PseudoLikelihoodData.from_maps(model, maps)
    return minimize_pseudo_likelihood(model, data, sigma=sigma, w0=w0, max_iter=max_iter)


def minimize_pseudo_likelihood(model: RomapModel, data: PseudoLikelihoodData, *,
                               sigma: float = DEFAULT_SIGMA, w0: np.ndarray | None = None,
                               max_iter: int = 500) -> np.ndarray:
    """L-BFGS-B on the penalised pseudo-likelihood of ``data`` within the model's weight bounds,
    from ``w0`` (default ``model.initial_weights()``) raised to the lower bounds."""
    start = model.initial_weights() if w0 is None else np.asarray(w0, dtype=float)
    bounds = model.weight_bounds()
    start = np.clip(start, [b[0] if b[0] is not None else -np.inf for b in bounds], None)
    from scipy.optimize import minimize  # noqa: PLC0415  (slow to import; only for fitting)

    result = minimize(objective, start, args=(data, sigma), jac=True, method="L-BFGS-B",
                      bounds=bounds, options={"maxiter": max_iter})
    return np.asarray(result.x, dtype=float)
