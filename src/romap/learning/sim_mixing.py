"""Training on real maps mixed with simulated ones, the simulated share chosen by nested CV.

The *sim weight* ``W`` is the size of the simulated part of a training set relative to the real
part: the first simulated hallways (in their fixed generated order) whose segments add up to
``W`` times the real training segments (:func:`romap.learning.sim_data.take_share`), so a
larger weight always adds hallways to a smaller one's. Sub-models and weights are then fitted
on the union as on any maps.

:func:`choose_sim_weight` picks ``W`` among candidates (fixed beforehand:
:data:`SIM_WEIGHT_CANDIDATES`) by leave-one-environment-out cross-validation over the *real*
training environments only: each inner fold trains on the other real environments plus their
share of simulated hallways, and is scored on the held-out real environment. Simulated maps are
never scored, the outer test environment is never seen; the best pooled accuracy wins, ties
going to the smaller weight.
"""

from __future__ import annotations

import warnings
from collections.abc import Sequence
from dataclasses import replace
from functools import partial
from pathlib import Path
from typing import Any

from romap.errors import RomapError
from romap.evaluation.cross_validation import cross_validate
from romap.evaluation.nested import group_by_source
from romap.evaluation.summary import summarize
from romap.inference.convergence import SamplerConvergenceWarning
from romap.learning.sim_data import take_share
from romap.learning.training import RomapLearner
from romap.segment_map import SegmentMap

#: Candidate sim weights of nested selection, fixed before any result was seen.
SIM_WEIGHT_CANDIDATES = (0.0, 0.25, 0.5, 1.0)


class SimMixedLearner(RomapLearner):
    """A :class:`RomapLearner` that adds ``weight`` times its real data in simulated hallways.

    Args:
        sim_maps: labelled simulated hallways, in the order they are taken.
        weight: the sim weight (0: real maps only).
        nested: candidate weights; when given (2 or more), ``fit`` first chooses the weight by
            :func:`choose_sim_weight` on its own training maps.
        **params: :class:`RomapLearner` parameters.
    """

    def __init__(self, sim_maps: Sequence[SegmentMap] = (), weight: float = 0.0, *,
                 nested: Sequence[float] | None = None, **params: Any) -> None:
        super().__init__(**params)
        self.sim_maps = list(sim_maps)
        self.weight = weight
        self.nested = None if nested is None else tuple(nested)

    def fit(self, maps: SegmentMap | Sequence[SegmentMap], on_round: Any = None
            ) -> SimMixedLearner:
        """Fit on ``maps`` plus the simulated share (chosen first when ``nested``)."""
        real = [maps] if isinstance(maps, SegmentMap) else list(maps)
        self.nested_scores_: dict[float, float] = {}
        if self.nested is not None and len(self.nested) > 1:
            self.weight, self.nested_scores_ = choose_sim_weight(
                real, self.sim_maps, self.nested, **self.learner_params())
        n_real = sum(len(m) for m in real)
        self.sim_used_ = take_share(self.sim_maps, self.weight, n_real)
        super().fit(real + self.sim_used_, on_round=on_round)
        self.n_real_hallways_, self.n_real_segments_ = len(real), n_real
        return self

    def learner_params(self) -> dict[str, Any]:
        """The :class:`RomapLearner` parameters of this learner."""
        params = self.get_params()
        params.update(method=self.method, mcmc=self.mcmc, mcmc_chains=self.mcmc_chains)
        return params


def _mixed(sim_maps: tuple[SegmentMap, ...], weight: float, params: dict[str, Any],
           seed: int) -> SimMixedLearner:
    return SimMixedLearner(sim_maps, weight, **{**params, "seed": seed})


def choose_sim_weight(real_maps: Sequence[SegmentMap], sim_maps: Sequence[SegmentMap],
                      candidates: Sequence[float], **params: Any
                      ) -> tuple[float, dict[float, float]]:
    """The candidate weight with the best inner LOEO pooled accuracy on the real environments
    (grouped by ``source``), and every candidate's accuracy. ``params`` are the
    :class:`RomapLearner` parameters; their ``seed`` seeds the inner folds."""
    seed = int(params.get("seed", 0))
    # Environments named by file name, not by the path given: fold seeds derive from the
    # names, so ``../data/a.map`` and ``/abs/data/a.map`` must give the same choice.
    environments = group_by_source(real_maps)
    names = [Path(env.name).name for env in environments]
    if len(set(names)) == len(names):
        environments = [replace(env, name=n) for env, n in zip(environments, names, strict=True)]
    if len(environments) < 2:
        msg = (f"choosing the sim weight needs real training maps from at least 2 environments "
               f"(distinct sources), got {len(environments)}")
        raise RomapError(msg)
    weights = sorted({float(w) for w in candidates})
    params = {k: v for k, v in params.items() if k != "seed"}  # each fold gets its own
    factories = {f"sim={w:g}": partial(_mixed, tuple(sim_maps), w, params) for w in weights}
    with warnings.catch_warnings():  # inner folds only score candidates
        warnings.simplefilter("ignore", SamplerConvergenceWarning)
        inner = cross_validate(factories, environments, base_seed=seed)
    scores = {w: summarize(inner, f"sim={w:g}").pooled_accuracy for w in weights}
    best = max(scores.values())
    return next(w for w in weights if scores[w] == best), scores
