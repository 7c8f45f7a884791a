"""Training RO-Map labellers: sub-models, pseudo-likelihood, optional MCMC maximum likelihood.

:class:`RomapLearner` is the :class:`~romap.labeler.Labeler` that cross-validation and
``romap train`` use. ``fit(maps)``

1. builds the templates of the feature set and fits their generative sub-models on the maps;
2. fits the weights by maximum pseudo-likelihood (exact and convex, log-likelihood weights
   bounded below by 0: :mod:`.pseudo_likelihood`);
3. with ``method="mcmc"``, refines them by MCMC maximum likelihood (:mod:`.mcmc_ml`) started from
   the pseudo-likelihood solution, with persistent Gibbs chains on every training map and the
   same bounds.

``predict(map)`` is the Labeler's: Gibbs sampling, most frequent label over the kept sweeps of
all chains, as in the paper. No hyper-parameter is chosen by a test environment's accuracy (the
MCMC settings come from the spread of weights learned on all four shared maps, see below).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import replace
from typing import Any

import numpy as np

from romap.errors import RomapError
from romap.labeler import Labeler
from romap.learning.mcmc_ml import MCMCResult, MCMCSettings, fit_mcmc
from romap.learning.partial import is_partial
from romap.learning.ro_map_sampler import RomapChainSampler
from romap.learning.threads import single_blas_thread
from romap.model import RomapModel
from romap.segment_map import SegmentMap

METHODS = ("pl", "mcmc")
#: MCMC learning settings used by ``romap train/evaluate --method mcmc``, set from the spread
#: over 5 seeds of the weights learned on all four shared maps (a, l, n, u together: the
#: environments held out by ``romap evaluate`` were in that data; no accuracy was used).
#: Mean std 0.10 for 8 rounds, last iterate; 0.042 for 16 rounds; 0.028 for 16 rounds
#: averaging the second half; 0.012 for 32 rounds averaged, whose mean is within 0.03 of the
#: 16-round one but twice slower.
DEFAULT_MCMC = MCMCSettings(max_rounds=16, first_burn_in=50, burn_in=10, n_samples=50,
                            min_ess=0.5, max_step=0.5, tol=0.01, average_from=0.5)


class RomapLearner(Labeler):
    """A :class:`Labeler` whose weights can also be learned by MCMC maximum likelihood.

    Args:
        features: feature set name (``lengths``, ``lengths+neighbors``, ``all``).
        method: ``pl`` (pseudo-likelihood) or ``mcmc`` (pseudo-likelihood, then MCMC ML).
        mcmc: settings of MCMC learning (its ``sigma`` is replaced by the labeler's ``sigma``);
            default :data:`DEFAULT_MCMC`.
        mcmc_chains: persistent chains per training hallway during MCMC learning (default 4).
        **params: the :class:`Labeler` parameters (``sigma``, ``n_chains``, ``n_sweeps``,
            ``burn_in``, ``seed``, ``backend``), with the Labeler's defaults.
    """

    def __init__(self, features: str = "all", *, method: str = "pl",
                 mcmc: MCMCSettings | None = None, mcmc_chains: int = 4,
                 **params: Any) -> None:
        super().__init__(features, **params)
        self.method = method
        self.mcmc = mcmc
        self.mcmc_chains = mcmc_chains

    def fit(self, maps: SegmentMap | Sequence[SegmentMap],
            on_round: Callable[[int, dict[str, float]], None] | None = None, *,
            start: RomapModel | None = None) -> RomapLearner:
        """Fit sub-models and weights on labelled ``maps`` (some may be partially labelled,
        ``start`` a model to begin from: :meth:`Labeler.fit`); ``on_round`` sees MCMC rounds."""
        if self.method not in METHODS:
            msg = f"unknown learning method {self.method!r}, expected one of {', '.join(METHODS)}"
            raise RomapError(msg)
        maps = [maps] if isinstance(maps, SegmentMap) else list(maps)
        if self.method == "mcmc" and (start is not None or any(is_partial(m) for m in maps)):
            msg = "MCMC learning needs fully labelled maps; use --method pl for partial labels"
            raise RomapError(msg)
        with single_blas_thread():
            return self._fit(maps, on_round, start)

    def _fit(self, maps: list[SegmentMap],
             on_round: Callable[[int, dict[str, float]], None] | None,
             start: RomapModel | None = None) -> RomapLearner:
        super().fit(maps, start=start)
        self.n_hallways_ = len(maps)
        self.n_segments_ = sum(len(m) for m in maps)
        self.pl_weights_ = self.weights_.copy()
        self.mcmc_result_: MCMCResult | None = None
        if self.method == "mcmc":
            model = self.model_
            settings = replace(self.mcmc or DEFAULT_MCMC, sigma=self.sigma)
            sampler = RomapChainSampler(model, maps, n_chains=self.mcmc_chains,
                                        backend=self.backend)
            lower = np.where(model.log_likelihood_mask(), 0.0, -np.inf)
            self.mcmc_result_ = fit_mcmc(sampler.true_features(), sampler, self.pl_weights_,
                                         settings, seed=self.seed, lower=lower,
                                         on_round=on_round)
            model.weights = np.asarray(self.mcmc_result_.weights, dtype=float)
            self._set_model(model)
        return self


def make_labeler(features: str = "all", *, method: str = "pl", seed: int = 0,
                 **params: Any) -> RomapLearner:
    """A fresh, unfitted labeller (the factory cross-validation calls per fold)."""
    return RomapLearner(features, method=method, seed=seed, **params)
