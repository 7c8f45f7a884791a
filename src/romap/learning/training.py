"""Training RO-Map labellers: sub-models, pseudo-likelihood, optional MCMC maximum likelihood.

:class:`RomapLearner` is the estimator cross-validation and ``romap train`` use. ``fit(maps)``

1. builds the templates of the feature set and fits their generative sub-models on the maps;
2. fits the weights by maximum pseudo-likelihood (exact and convex: :mod:`.pseudo_likelihood`);
3. with ``method="mcmc"``, refines them by MCMC maximum likelihood (:mod:`.mcmc_ml`) started from
   the pseudo-likelihood solution, with persistent Gibbs chains on every training map.

``predict(map)`` labels by Gibbs sampling: the most frequent label over the kept sweeps of all
chains, as in the paper. Every hyper-parameter below is fixed beforehand, not tuned on test data.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import replace

import numpy as np
from scipy.optimize import minimize

from romap.errors import RomapError
from romap.inference.gibbs import gibbs
from romap.learning.mcmc_ml import MCMCResult, MCMCSettings, fit_mcmc
from romap.learning.pseudo_likelihood import DEFAULT_SIGMA, PseudoLikelihoodData, objective
from romap.learning.ro_map_sampler import RomapChainSampler
from romap.model.model import RomapModel
from romap.segment_map import SegmentMap

METHODS = ("pl", "mcmc")


def weight_lower_bounds(model: RomapModel) -> np.ndarray:
    """0 for log-likelihood features, ``-inf`` for indicators.

    A log-likelihood feature with a negative weight would make unlikely values (a Door far from
    its Wall) more probable: meaningless for a generative sub-model, and under such weights the
    Gibbs chains run into states with enormous feature values that wreck MCMC learning. The
    log-likelihood features are those :meth:`RomapModel.initial_weights` starts at 1.
    """
    return np.where(model.initial_weights() > 0, 0.0, -np.inf)


def fit_pl_bounded(model: RomapModel, maps: Sequence[SegmentMap], *, sigma: float,
                   lower: np.ndarray, max_iter: int = 500) -> np.ndarray:
    """Maximum pseudo-likelihood weights with lower bounds (L-BFGS-B on the model's objective)."""
    data = PseudoLikelihoodData.from_maps(model, maps)
    start = np.maximum(model.initial_weights(), lower)
    bounds = [(None if not np.isfinite(lo) else float(lo), None) for lo in lower]
    result = minimize(objective, start, args=(data, sigma), jac=True, method="L-BFGS-B",
                      bounds=bounds, options={"maxiter": max_iter})
    return np.asarray(result.x, dtype=float)


class RomapLearner:
    """An RO-Map labeller in the scikit-learn manner (parameters only until ``fit``).

    Args:
        features: feature set name (``lengths``, ``lengths+neighbors``, ``all``).
        method: ``pl`` (pseudo-likelihood) or ``mcmc`` (pseudo-likelihood, then MCMC ML).
        sigma: prior standard deviation of every weight (both methods).
        n_chains, n_sweeps, burn_in: Gibbs sampling for ``predict`` (chains, sweeps per chain
            including burn-in, discarded sweeps).
        mcmc: settings of MCMC learning (its ``sigma`` is replaced by ``sigma``).
        mcmc_chains: persistent chains per training hallway during MCMC learning.
        seed: seeds both learning and labelling.
        backend: Gibbs backend, ``auto`` (numba when possible), ``numba`` or ``numpy``.
    """

    def __init__(self, features: str = "all", *, method: str = "pl",
                 sigma: float = DEFAULT_SIGMA, n_chains: int = 4, n_sweeps: int = 500,
                 burn_in: int = 100, mcmc: MCMCSettings | None = None, mcmc_chains: int = 4,
                 seed: int = 0, backend: str = "auto") -> None:
        self.features = features
        self.method = method
        self.sigma = sigma
        self.n_chains = n_chains
        self.n_sweeps = n_sweeps
        self.burn_in = burn_in
        self.mcmc = mcmc
        self.mcmc_chains = mcmc_chains
        self.seed = seed
        self.backend = backend

    def fit(self, maps: Sequence[SegmentMap],
            on_round: Callable[[int, dict[str, float]], None] | None = None) -> RomapLearner:
        """Fit sub-models and weights on labelled ``maps``; ``on_round`` sees MCMC rounds."""
        if self.method not in METHODS:
            msg = f"unknown learning method {self.method!r}, expected one of {', '.join(METHODS)}"
            raise RomapError(msg)
        if not maps:
            msg = "cannot train on zero maps"
            raise RomapError(msg)
        model = RomapModel.from_feature_set(self.features)
        model.fit_submodels(maps)
        lower = weight_lower_bounds(model)
        weights = fit_pl_bounded(model, maps, sigma=self.sigma, lower=lower)
        self.pl_weights_ = weights.copy()
        self.mcmc_result_: MCMCResult | None = None
        if self.method == "mcmc":
            settings = replace(self.mcmc or MCMCSettings(), sigma=self.sigma)
            sampler = RomapChainSampler(model, maps, n_chains=self.mcmc_chains,
                                        backend=self.backend)
            self.mcmc_result_ = fit_mcmc(sampler.true_features(), sampler, weights, settings,
                                         seed=self.seed, lower=lower, on_round=on_round)
            weights = self.mcmc_result_.weights
        model.weights = np.asarray(weights, dtype=float)
        self.model_ = model
        return self

    def _check(self) -> RomapModel:
        if not hasattr(self, "model_"):
            msg = "RO-Map labeller is not fitted; call fit(maps) first"
            raise RomapError(msg)
        return self.model_

    def predict(self, seg_map: SegmentMap) -> SegmentMap:
        """A copy of ``seg_map`` with ``labels`` (most frequent sample) and ``marginals``."""
        result = gibbs(self._check(), seg_map, n_chains=self.n_chains, n_sweeps=self.n_sweeps,
                       burn_in=self.burn_in, seed=self.seed, backend=self.backend)
        return replace(seg_map.copy(), labels=result.labels, marginals=result.marginals)

    def predict_proba(self, seg_map: SegmentMap) -> np.ndarray:
        """(N, 3) label marginals from Gibbs sampling."""
        return self.predict(seg_map).marginals


def make_labeler(features: str = "all", *, method: str = "pl", seed: int = 0,
                 **params: object) -> RomapLearner:
    """A fresh, unfitted labeller (the factory cross-validation calls per fold)."""
    return RomapLearner(features, method=method, seed=seed, **params)  # type: ignore[arg-type]
