"""The methods compared by ``romap evaluate``: RO-Map feature sets and per-segment baselines.

Each method is a picklable factory ``seed -> estimator`` (see
:data:`~romap.evaluation.cross_validation.EstimatorFactory`), so folds can run in worker
processes. The RO-Map feature set ``lengths`` is the model without its relational features
(one clique per segment, so its pseudo-likelihood is the exact likelihood); it is the paper's
first column and the "RO-Map without relations" baseline at once.
"""

from __future__ import annotations

from functools import partial

from romap.baselines.classifiers import MajorityClassifier, SegmentClassifier, sklearn_available
from romap.evaluation.cross_validation import Estimator, EstimatorFactory

#: RO-Map feature sets, in the order of the paper's Table 1.
FEATURE_SETS = ("lengths", "lengths+neighbors", "all")
#: Baselines by short name; the scikit-learn ones need the optional extra.
BASELINES = ("gbt", "logreg", "majority")
_SKLEARN_KIND = {"gbt": "gradient_boosting", "logreg": "logistic_regression"}


def _romap_estimator(features: str, method: str, seed: int) -> Estimator:
    from romap.learning.training import make_labeler  # noqa: PLC0415 - model import is heavy

    return make_labeler(features, method=method, seed=seed)


def romap_factory(features: str, method: str = "pl") -> EstimatorFactory:
    """Factory of RO-Map labellers of ``features`` trained by ``method`` (``pl`` or ``mcmc``)."""
    return partial(_romap_estimator, features, method)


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
