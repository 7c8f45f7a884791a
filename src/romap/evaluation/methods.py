"""The methods compared by ``romap evaluate``: RO-Map feature sets and per-segment baselines.

Each method is a picklable factory ``seed -> estimator`` (see
:data:`~romap.evaluation.cross_validation.EstimatorFactory`), so folds can run in worker
processes. The RO-Map feature set ``lengths`` is the model without its relational features
(one clique per segment, so its pseudo-likelihood is the exact likelihood); it is the paper's
first column and the "RO-Map without relations" baseline at once.
"""

from __future__ import annotations

from collections.abc import Sequence
from functools import partial

from romap.baselines.classifiers import MajorityClassifier, SegmentClassifier, sklearn_available
from romap.evaluation.cross_validation import Estimator, EstimatorFactory

#: RO-Map feature sets, in the order of the paper's Table 1.
FEATURE_SETS = ("lengths", "lengths+neighbors", "all")
#: Feature sets selectable by name (``--features``): the paper's plus ``all_t`` (``all`` with
#: Student-t length and indentation sub-models; docs/evaluation.md, "Robustness to unseen door
#: types"), ``rows`` (door rows), ``all_u`` (a uniform baseline for groups without Walls) and
#: ``all_ud`` (``all_u`` with double-width doors), ``all_udr`` (``all_ud`` with the recess shape;
#: docs/model.md). Not evaluated unless asked for.
SELECTABLE_FEATURE_SETS = (*FEATURE_SETS, "all_t", "rows", "all_u", "all_ud", "all_udr")
#: Baselines by short name; the scikit-learn ones need the optional extra.
BASELINES = ("gbt", "logreg", "majority")
_SKLEARN_KIND = {"gbt": "gradient_boosting", "logreg": "logistic_regression"}


#: Labeller parameters that only say how to sample (``--sampler shipped`` copies these).
SAMPLER_PARAMS = ("n_chains", "n_sweeps", "burn_in", "start", "anneal", "n_temps", "min_beta",
                  "swap_every", "block_every", "decision", "exact_states", "max_mcse",
                  "max_sweeps", "block_moves")


def shipped_sampler() -> dict[str, object]:
    """The packaged default model's sampler settings (exact units, convergence rule, moves)."""
    from romap.learning.defaults import default_model  # noqa: PLC0415 - model import is heavy

    params = default_model().get_params()
    return {k: params[k] for k in SAMPLER_PARAMS}


def _romap_estimator(features: str, method: str, sigma: float | None,
                     sampler: tuple[tuple[str, object], ...], seed: int) -> Estimator:
    from romap.learning.training import make_labeler  # noqa: PLC0415 - model import is heavy

    params = {} if sigma is None else {"sigma": sigma}
    return make_labeler(features, method=method, seed=seed, **params, **dict(sampler))


def romap_factory(features: str, method: str = "pl",
                  sigmas: Sequence[float] | None = None,
                  sampler: dict[str, object] | None = None) -> EstimatorFactory:
    """Factory of RO-Map labellers of ``features`` trained by ``method`` (``pl`` or ``mcmc``).

    With several ``sigmas`` the prior's sigma is chosen per fold by nested leave-one-environment
    -out validation inside the training environments (:mod:`romap.evaluation.nested`).
    ``sampler``: labeller parameters of the sampler (None: the labeller's defaults, the plain
    4 x 1,000 sweeps; :func:`shipped_sampler` for the shipped model's).
    """
    frozen = tuple(sorted((sampler or {}).items()))
    if not sigmas:
        return partial(_romap_estimator, features, method, None, frozen)
    from romap.evaluation.nested import nested_factory  # noqa: PLC0415

    return nested_factory([(f"sigma={s:g}", partial(_romap_estimator, features, method, s,
                                                    frozen))
                           for s in sigmas])


def learner_settings(method: str) -> dict[str, object]:
    """The fixed hyper-parameters of the RO-Map learners (recorded in the evaluation JSON)."""
    from dataclasses import asdict  # noqa: PLC0415

    from romap.learning.training import DEFAULT_MCMC, make_labeler  # noqa: PLC0415

    learner = make_labeler("all", method=method)
    settings: dict[str, object] = {k: v for k, v in learner.get_params().items()
                                   if k not in {"features", "seed"}}
    settings["method"] = method
    if method == "mcmc":
        settings["mcmc"] = {**asdict(DEFAULT_MCMC), "sigma": learner.sigma,
                            "chains_per_hallway": learner.mcmc_chains}
    return settings


def baseline_factory(name: str) -> EstimatorFactory:
    """Factory of the baseline ``name`` (one of :data:`BASELINES`)."""
    if name == "majority":
        return MajorityClassifier
    return partial(SegmentClassifier, _SKLEARN_KIND[name])


def available_baselines(names: tuple[str, ...] = BASELINES) -> tuple[list[str], list[str]]:
    """``(usable, skipped)``: the scikit-learn baselines are skipped when it is missing."""
    have_sklearn = sklearn_available()
    usable = [n for n in names if n not in _SKLEARN_KIND or have_sklearn]
    return usable, [n for n in names if n not in usable]
