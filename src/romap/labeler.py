"""`Labeler`: the RO-Map as a scikit-learn style estimator (fit / predict / save / load).

``Labeler(...)`` only stores parameters; :meth:`Labeler.fit` estimates the templates'
sub-models from labelled maps and the weights by maximum pseudo-likelihood, setting the
attributes that end in ``_``. :meth:`Labeler.predict` runs the Gibbs sampler.
"""

from __future__ import annotations

import json
import math
import warnings
from collections.abc import Sequence
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np

from romap.errors import InputError, RomapError
from romap.inference.adaptive import DEFAULT_MAX_SWEEPS, StoppingRule
from romap.inference.convergence import (
    RHAT_THRESHOLD,
    SamplerConvergenceWarning,
    warn_if_unconverged,
)
from romap.inference.gibbs import GibbsResult, gibbs
from romap.inference.trusted import UNCONVERGED, MapLabelling, label_map, unconverged_message
from romap.io.atomic import atomic_write_text
from romap.learning.partial import fit_partial, is_partial
from romap.learning.pseudo_likelihood import DEFAULT_SIGMA, fit_pseudo_likelihood
from romap.model import RomapModel
from romap.model.template import template_by_name
from romap.segment_map import SegmentMap

FORMAT_NAME = "romap-model"
FORMAT_VERSION = 1
_PARAMS = ("features", "sigma", "n_chains", "n_sweeps", "burn_in", "seed", "backend", "start",
           "anneal", "n_temps", "min_beta", "swap_every", "block_every", "decision", "exact_states",
           "max_mcse", "max_sweeps", "block_moves")
_INT_PARAMS = ("n_chains", "n_sweeps", "burn_in", "seed", "anneal", "n_temps", "swap_every",
               "block_every", "exact_states", "max_sweeps")


class Labeler:
    """Label segments Wall / Door / Other with an RO-Map.

    Args:
        features: feature set name (``lengths``, ``lengths+neighbors``, ``all``) or a list of
            registered template names.
        sigma: std of the Gaussian prior on each weight (pseudo-likelihood fit), default 3.0.
        n_chains: Gibbs chains per hallway (default 4).
        n_sweeps: sweeps per chain including burn-in (default 1000).
        burn_in: sweeps discarded per chain (default 200).
        seed: random seed of the sampler.
        backend: ``auto`` (numba kernel when possible), ``numba`` or ``numpy``.
        start, anneal, n_temps, min_beta, swap_every, block_every, decision: sampler options
            of :func:`romap.inference.gibbs.gibbs` (initial labels, annealed burn-in sweeps,
            parallel-tempering replicas, hottest inverse temperature, sweeps between swaps and
            between block-move passes, how final labels are chosen).
        exact_states: units with at most this many labellings (3^n) are labelled exactly by
            enumeration in :meth:`predict` (0: never; :mod:`romap.inference.exact_units`).
        max_mcse: in :meth:`predict`, keep sampling a unit in chunks until every marginal's
            Monte Carlo error is at most this and R-hat passes (0: the fixed ``n_sweeps``;
            :mod:`romap.inference.adaptive`).
        max_sweeps: cap of sweeps per chain of that rule.
        block_moves: the moves of a block pass, ``all`` or ``cluster`` (cluster moves only).

    :meth:`predict` warns (:class:`~romap.inference.convergence.SamplerConvergenceWarning`)
    when the chains fail the R-hat check.
    """

    def __init__(self, features: str | Sequence[str] = "all", *, sigma: float = DEFAULT_SIGMA,
                 n_chains: int = 4, n_sweeps: int = 1000, burn_in: int = 200, seed: int = 0,
                 backend: str = "auto", start: str = "random", anneal: int = 0,
                 n_temps: int = 1, min_beta: float = 0.3, swap_every: int = 10,
                 block_every: int = 0, decision: str = "counts",
                 exact_states: int = 0, max_mcse: float = 0.0,
                 max_sweeps: int = DEFAULT_MAX_SWEEPS, block_moves: str = "all") -> None:
        self.features = features
        self.sigma = sigma
        self.n_chains = n_chains
        self.n_sweeps = n_sweeps
        self.burn_in = burn_in
        self.seed = seed
        self.backend = backend
        self.start = start
        self.anneal = anneal
        self.n_temps = n_temps
        self.min_beta = min_beta
        self.swap_every = swap_every
        self.block_every = block_every
        self.decision = decision
        self.exact_states = exact_states
        self.max_mcse = max_mcse
        self.max_sweeps = max_sweeps
        self.block_moves = block_moves

    # ----- estimator protocol -----------------------------------------------------------
    def get_params(self) -> dict[str, Any]:
        """Constructor parameters."""
        return {k: getattr(self, k) for k in _PARAMS}

    def fit(self, maps: SegmentMap | Sequence[SegmentMap], *,
            start: RomapModel | None = None) -> Labeler:
        """Fit sub-models and weights on labelled maps.

        Maps where only some segments have a true label, or a ``start`` model (e.g. the
        default one) to begin from, go through :func:`romap.learning.partial.fit_partial`.
        """
        maps = [maps] if isinstance(maps, SegmentMap) else list(maps)
        if not maps:
            msg = "fit needs at least one labelled map"
            raise RomapError(msg)
        if start is not None or any(is_partial(m) for m in maps):
            self._set_model(fit_partial(self.features, maps, sigma=self.sigma, start=start,
                                        seed=self.seed, backend=self.backend))
            return self
        model = RomapModel.from_feature_set(self.features).fit_submodels(maps)
        model.weights = fit_pseudo_likelihood(model, maps, sigma=self.sigma)
        self._set_model(model)
        return self

    @classmethod
    def from_model(cls, model: RomapModel, **params: Any) -> Labeler:
        """A fitted labeler around an existing model (e.g. weights learned by MCMC)."""
        labeler = cls(features=[t.name for t in model.templates], **params)
        labeler._set_model(model)
        return labeler

    def _set_model(self, model: RomapModel) -> None:
        self.model_ = model
        self.weights_ = model.weights.copy()
        self.feature_names_ = model.feature_names
        self.submodels_ = {t.name: t.get_params() for t in model.templates}

    def _fitted_model(self) -> RomapModel:
        model = getattr(self, "model_", None)
        if model is None:
            msg = "this Labeler is not fitted yet: call fit(maps) or Labeler.load(path) first"
            raise RomapError(msg)
        return model

    def sample(self, seg_map: SegmentMap, *, keep_samples: bool = False) -> GibbsResult:
        """Run the Gibbs sampler on ``seg_map`` with this labeler's settings."""
        return gibbs(self._fitted_model(), seg_map, n_chains=self.n_chains,
                     n_sweeps=self.n_sweeps, burn_in=self.burn_in, seed=self.seed,
                     backend=self.backend, keep_samples=keep_samples, start=self.start,
                     anneal=self.anneal, n_temps=self.n_temps, min_beta=self.min_beta,
                     swap_every=self.swap_every, block_every=self.block_every,
                     decision=self.decision, block_moves=self.block_moves)

    @property
    def trusted(self) -> bool:
        """Whether :meth:`predict` labels small units exactly or samples to convergence."""
        return self.exact_states > 0 or self.max_mcse > 0

    def stopping_rule(self) -> StoppingRule:
        """The convergence rule of :meth:`predict` (a cap of ``n_sweeps`` when it is off)."""
        if self.max_mcse <= 0:
            return StoppingRule(max_rhat=RHAT_THRESHOLD, max_mcse=math.inf,
                                batch=max((self.n_sweeps - self.burn_in) // 2, 1),
                                max_sweeps=self.n_sweeps)
        return StoppingRule(max_mcse=self.max_mcse, max_sweeps=self.max_sweeps)

    def label(self, seg_map: SegmentMap) -> MapLabelling:
        """Labels, marginals and per-unit reports (exact or sampled to convergence)."""
        return label_map(self._fitted_model(), seg_map, exact_states=self.exact_states,
                         rule=self.stopping_rule(), n_chains=self.n_chains,
                         n_sweeps=self.n_sweeps, burn_in=self.burn_in, seed=self.seed,
                         backend=self.backend, start=self.start, anneal=self.anneal,
                         n_temps=self.n_temps, min_beta=self.min_beta,
                         swap_every=self.swap_every, block_every=self.block_every,
                         decision=self.decision, block_moves=self.block_moves)

    def predict(self, seg_map: SegmentMap) -> SegmentMap:
        """A copy of ``seg_map`` with ``labels`` (see ``decision``) and ``marginals``; warns
        when the chains disagree (R-hat check) or a unit hit the sampling cap."""
        if not self.trusted:
            result = self.sample(seg_map)
            warn_if_unconverged(result.rhat, _where(seg_map))
            return replace(seg_map.copy(), labels=result.labels, marginals=result.marginals)
        out = self.label(seg_map)
        rule = self.stopping_rule()
        for unit in out.units:
            if unit.method == UNCONVERGED:
                where = _where(seg_map.subset(unit.index))
                warnings.warn(SamplerConvergenceWarning(
                    unconverged_message(unit, rule, where), where,
                    len(unit.index), len(unit.index)), stacklevel=2)
        return replace(seg_map.copy(), labels=out.labels, marginals=out.marginals,
                       inference=out.methods())

    def predict_proba(self, seg_map: SegmentMap) -> np.ndarray:
        """(N, 3) sampled marginals of W, D, O."""
        return self.sample(seg_map).marginals

    # ----- persistence ------------------------------------------------------------------
    def to_dict(self) -> dict[str, Any]:
        """The saved document: format name and version, parameters, model."""
        params = self.get_params()
        if not isinstance(params["features"], str):
            params["features"] = list(params["features"])
        return {"format": FORMAT_NAME, "format_version": FORMAT_VERSION, "params": params,
                "model": self._fitted_model().to_dict()}

    def save(self, path: str | Path) -> None:
        """Write the fitted labeler as JSON, atomically."""
        atomic_write_text(path, json.dumps(self.to_dict(), indent=1) + "\n")

    @classmethod
    def load(cls, path: str | Path) -> Labeler:
        """Read a labeler saved by :meth:`save`; refuses other formats and versions."""
        from romap.learning.model_schema import (  # noqa: PLC0415
            check_template_params,
            read_model_document,
        )

        doc = read_model_document(path)  # keys, types and ranges, naming file and key
        try:
            for i, entry in enumerate(doc["model"]["templates"]):
                fresh = template_by_name(entry["name"]).get_params()
                check_template_params(path, fresh, entry["params"],
                                      f"model.templates[{i}].params")
        except InputError:
            raise
        except RomapError as err:
            raise InputError(path, f"malformed model file: {err}") from None
        try:
            params = {k: doc["params"][k] for k in _PARAMS if k in doc["params"]}
            _check_params(params)
            model = RomapModel.from_dict(doc["model"])
        except KeyError as err:
            raise InputError(path, f"malformed model file: missing key {err}") from None
        except (TypeError, ValueError) as err:
            raise InputError(path, f"malformed model file: {err}") from None
        except RomapError as err:
            raise InputError(path, f"malformed model file: {err}") from None
        if model.feature_names != list(doc["model"].get("feature_names", model.feature_names)):
            raise InputError(path, "feature names do not match the templates")
        if not np.all(np.isfinite(model.weights)):
            raise InputError(path, "model weights must be finite numbers")
        negative = np.flatnonzero(model.log_likelihood_mask() & (model.weights < 0))
        if len(negative):
            k = int(negative[0])
            raise InputError(path, f"weight of log-likelihood feature "
                             f"{model.feature_names[k]!r} is {model.weights[k]:g}, must be >= 0")
        labeler = cls(**params)
        labeler._set_model(model)
        return labeler


def _check_params(params: dict[str, Any]) -> None:
    """Raise ValueError unless saved parameters have the types the constructor expects."""
    for key in _INT_PARAMS:
        if key in params and (isinstance(params[key], bool) or not isinstance(params[key], int)):
            msg = f"params.{key} must be an integer, got {params[key]!r}"
            raise ValueError(msg)
    for key in ("sigma", "min_beta", "max_mcse"):
        if key in params and (isinstance(params[key], bool)
                              or not isinstance(params[key], int | float)):
            msg = f"params.{key} must be a number, got {params[key]!r}"
            raise ValueError(msg)
    features = params.get("features", "all")
    if not (isinstance(features, str) or (isinstance(features, list)
                                          and all(isinstance(f, str) for f in features))):
        msg = f"params.features must be a name or a list of names, got {features!r}"
        raise ValueError(msg)
    for key in ("backend", "start", "decision", "block_moves"):
        if key in params and not isinstance(params[key], str):
            msg = f"params.{key} must be a string, got {params[key]!r}"
            raise ValueError(msg)


def _where(seg_map: SegmentMap) -> str:
    """Where a warning applies, named as in the pictures: ``room R7`` / ``hall R3`` for one
    room or hall (a room's labelling unit is hallway 0 of its view, so hallway numbers would
    mislead), ``hallway L2`` (or ``hallways L1, L2``) otherwise; the source when neither."""
    if seg_map.regions is not None and seg_map.region_table:
        rids = [int(r) for r in np.unique(seg_map.regions) if r in seg_map.region_table]
        if len(rids) == 1 and seg_map.region_table[rids[0]].kind != "hallway":
            return f"{seg_map.region_table[rids[0]].kind} R{rids[0]}"
    ids = [int(h) for h in np.unique(seg_map.hallways) if h >= 0]
    if len(ids) == 1:
        return f"hallway L{ids[0]}"
    if ids:
        return "hallways " + ", ".join(f"L{h}" for h in ids)
    return str(seg_map.source or "map")
