"""Per-method summaries of a cross-validation run: the numbers of the paper's Tables 1 and 2.

For each method and repeat: accuracy per environment averaged over its hallways (Table 1), pooled
accuracy over every test segment, the confusion counts pooled over the test environments
(Table 2), per-class precision and recall, and seconds per fold. Over repeats (seeds) the mean and
standard deviation are reported; the confusion counts are those of repeat 0 (integers, as in the
paper) and, for several repeats, also their mean.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from romap.evaluation.cross_validation import CVResult, FoldResult
from romap.evaluation.metrics import confusion_matrix, mean_hallway_accuracy, precision_recall


@dataclass
class MethodSummary:
    """Everything reported for one method (see the module docstring)."""

    name: str
    environments: list[str]
    per_environment: dict[str, float]
    per_environment_std: dict[str, float]
    pooled_accuracy: float
    pooled_accuracy_std: float
    pooled_per_repeat: list[float]
    confusion: np.ndarray
    confusion_mean: np.ndarray
    precision: np.ndarray
    recall: np.ndarray
    seconds_per_fold: float
    seconds_per_fold_max: float
    seconds_total: float
    chosen: dict[str, list[str]] | None = None

    def to_json(self) -> dict[str, object]:
        """A JSON-ready dict (NaN written as null)."""
        return {
            "pooled_accuracy": _num(self.pooled_accuracy),
            "pooled_accuracy_std": _num(self.pooled_accuracy_std),
            "pooled_accuracy_per_seed": [_num(v) for v in self.pooled_per_repeat],
            "per_environment": {k: _num(v) for k, v in self.per_environment.items()},
            "per_environment_std": {k: _num(v) for k, v in self.per_environment_std.items()},
            "mean_environment_accuracy": _num(float(np.mean(list(self.per_environment.values())))),
            "confusion": self.confusion.astype(int).tolist(),
            "confusion_mean_over_seeds": [[_num(v) for v in row] for row in self.confusion_mean],
            "precision": {c: _num(v) for c, v in zip("WDO", self.precision, strict=True)},
            "recall": {c: _num(v) for c, v in zip("WDO", self.recall, strict=True)},
            "seconds": _num(self.seconds_per_fold),
            "seconds_per_fold_max": _num(self.seconds_per_fold_max),
            "seconds_total": _num(self.seconds_total),
            **({"chosen_per_fold": self.chosen} if self.chosen else {}),
        }


def _num(value: float) -> float | None:
    return None if value is None or not np.isfinite(value) else round(float(value), 6)


def _pooled(folds: list[FoldResult]) -> float:
    correct = sum(int(np.sum((t >= 0) & (t == p))) for f in folds
                  for t, p in zip(f.true, f.predicted, strict=True))
    total = sum(int(np.sum(t >= 0)) for f in folds for t in f.true)
    return correct / total if total else float("nan")


def _confusion(folds: list[FoldResult]) -> np.ndarray:
    total = np.zeros((3, 3), dtype=np.int64)
    for f in folds:
        for t, p in zip(f.true, f.predicted, strict=True):
            total += confusion_matrix(t, p)
    return total


def summarize(result: CVResult, method: str) -> MethodSummary:
    """The summary of one method of ``result``."""
    envs = result.environments
    per_env = np.full((result.n_repeats, len(envs)), np.nan)
    pooled, confusions = [], []
    for rep in range(result.n_repeats):
        folds = result.of(method, rep)
        by_env = {f.fold: f for f in folds}
        for j, env in enumerate(envs):
            fold = by_env[env]
            per_env[rep, j] = mean_hallway_accuracy(list(zip(fold.true, fold.predicted,
                                                             strict=True)))
        pooled.append(_pooled(folds))
        confusions.append(_confusion(folds))
    seconds = [f.seconds for f in result.of(method)]
    chosen = {env: [f.chosen for f in result.of(method) if f.fold == env and f.chosen]
              for env in envs}
    precision, recall = precision_recall(confusions[0])
    ddof = 1 if result.n_repeats > 1 else 0
    return MethodSummary(
        name=method, environments=list(envs),
        per_environment={e: float(np.mean(per_env[:, j])) for j, e in enumerate(envs)},
        per_environment_std={e: float(np.std(per_env[:, j], ddof=ddof))
                             for j, e in enumerate(envs)},
        pooled_accuracy=float(np.mean(pooled)),
        pooled_accuracy_std=float(np.std(pooled, ddof=ddof)),
        pooled_per_repeat=[float(v) for v in pooled],
        confusion=confusions[0], confusion_mean=np.mean(confusions, axis=0),
        precision=precision, recall=recall,
        seconds_per_fold=float(np.mean(seconds)), seconds_per_fold_max=float(np.max(seconds)),
        seconds_total=float(np.sum(seconds)),
        chosen={e: c for e, c in chosen.items() if c} or None,
    )
