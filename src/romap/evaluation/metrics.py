"""Classification metrics of labelled maps: confusion counts, accuracies, precision and recall.

Conventions follow the paper's Table 2: the confusion matrix has rows for the true label and
columns for the predicted label, in :class:`~romap.labels.Label` order (Wall, Door, Other).
Segments whose true label is unknown are ignored; a prediction of ``UNLABELLED`` counts as wrong.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from romap.labels import N_LABELS


def confusion_matrix(true: np.ndarray, predicted: np.ndarray) -> np.ndarray:
    """(3, 3) int counts, ``[t, p]`` = segments of true label ``t`` predicted ``p``.

    Segments with an unknown true label are skipped; unlabelled predictions are dropped from the
    matrix (they make the row sum smaller than the class count, so accuracies from
    :func:`accuracy` still count them as errors).
    """
    true = np.asarray(true, dtype=np.int64).ravel()
    predicted = np.asarray(predicted, dtype=np.int64).ravel()
    if true.shape != predicted.shape:
        msg = f"true and predicted labels differ in size: {true.size} vs {predicted.size}"
        raise ValueError(msg)
    keep = (true >= 0) & (true < N_LABELS) & (predicted >= 0) & (predicted < N_LABELS)
    flat = true[keep] * N_LABELS + predicted[keep]
    return np.bincount(flat, minlength=N_LABELS * N_LABELS).reshape(N_LABELS, N_LABELS)


def accuracy(true: np.ndarray, predicted: np.ndarray) -> float:
    """Fraction of segments with a known true label whose prediction equals it (NaN if none)."""
    true = np.asarray(true).ravel()
    predicted = np.asarray(predicted).ravel()
    known = true >= 0
    if not np.any(known):
        return float("nan")
    return float(np.mean(true[known] == predicted[known]))


def mean_hallway_accuracy(pairs: Sequence[tuple[np.ndarray, np.ndarray]]) -> float:
    """Accuracy averaged over hallways, each given as ``(true, predicted)`` (paper's Table 1).

    Hallways without any known true label are left out of the average.
    """
    values = [accuracy(t, p) for t, p in pairs]
    values = [v for v in values if not np.isnan(v)]
    return float(np.mean(values)) if values else float("nan")


def confusion_accuracy(confusion: np.ndarray, n_known: int | None = None) -> float:
    """Pooled accuracy from confusion counts: trace over ``n_known`` (NaN when zero).

    ``n_known`` is the number of segments with a known true label; give it to count unlabelled
    predictions (which :func:`confusion_matrix` leaves out) as errors, as :func:`accuracy` does.
    Default: the matrix total, i.e. the accuracy over the labelled predictions only.
    """
    total = float(np.sum(confusion) if n_known is None else n_known)
    return float(np.trace(confusion)) / total if total > 0 else float("nan")


def precision_recall(confusion: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per-class precision (column-wise) and recall (row-wise); NaN where undefined."""
    confusion = np.asarray(confusion, dtype=float)
    diag = np.diag(confusion)
    with np.errstate(invalid="ignore", divide="ignore"):
        precision = np.where(confusion.sum(axis=0) > 0, diag / confusion.sum(axis=0), np.nan)
        recall = np.where(confusion.sum(axis=1) > 0, diag / confusion.sum(axis=1), np.nan)
    return precision, recall
