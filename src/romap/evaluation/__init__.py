"""Leave-one-environment-out evaluation: folds, metrics, the paper's tables, JSON and plots."""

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
