"""Leave-one-environment-out evaluation: folds, metrics, the paper's tables, JSON and plots."""

from __future__ import annotations

from typing import TYPE_CHECKING

from romap._lazy import lazy_exports

if TYPE_CHECKING:
    from romap.evaluation.cross_validation import (
        CVResult,
        Environment,
        Estimator,
        EstimatorFactory,
        FoldResult,
        cross_validate,
        environment_from_map,
        fold_seed,
        load_environments,
    )
    from romap.evaluation.metrics import (
        accuracy,
        confusion_accuracy,
        confusion_matrix,
        mean_hallway_accuracy,
        precision_recall,
    )
    from romap.evaluation.report import evaluation_json, format_table1, format_table2
    from romap.evaluation.summary import MethodSummary, summarize

#: Public names and their modules, imported on first use (see :mod:`romap._lazy`).
_EXPORTS = {
    "CVResult": "romap.evaluation.cross_validation",
    "Environment": "romap.evaluation.cross_validation",
    "Estimator": "romap.evaluation.cross_validation",
    "EstimatorFactory": "romap.evaluation.cross_validation",
    "FoldResult": "romap.evaluation.cross_validation",
    "MethodSummary": "romap.evaluation.summary",
    "accuracy": "romap.evaluation.metrics",
    "confusion_accuracy": "romap.evaluation.metrics",
    "confusion_matrix": "romap.evaluation.metrics",
    "cross_validate": "romap.evaluation.cross_validation",
    "environment_from_map": "romap.evaluation.cross_validation",
    "evaluation_json": "romap.evaluation.report",
    "fold_seed": "romap.evaluation.cross_validation",
    "format_table1": "romap.evaluation.report",
    "format_table2": "romap.evaluation.report",
    "load_environments": "romap.evaluation.cross_validation",
    "mean_hallway_accuracy": "romap.evaluation.metrics",
    "precision_recall": "romap.evaluation.metrics",
    "summarize": "romap.evaluation.summary",
}
__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)

__all__ = [
    "CVResult",
    "Environment",
    "Estimator",
    "EstimatorFactory",
    "FoldResult",
    "MethodSummary",
    "accuracy",
    "confusion_accuracy",
    "confusion_matrix",
    "cross_validate",
    "environment_from_map",
    "evaluation_json",
    "fold_seed",
    "format_table1",
    "format_table2",
    "load_environments",
    "mean_hallway_accuracy",
    "precision_recall",
    "summarize",
]
