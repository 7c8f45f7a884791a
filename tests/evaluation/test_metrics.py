"""Confusion counts, accuracies, precision and recall against hand-computed answers."""

from __future__ import annotations

import numpy as np
import pytest

from romap.evaluation import (
    accuracy,
    confusion_accuracy,
    confusion_matrix,
    mean_hallway_accuracy,
    precision_recall,
)


def test_confusion_rows_are_truth_columns_prediction() -> None:
    true = np.array([0, 0, 1, 1, 2, 2, 2])
    pred = np.array([0, 1, 1, 1, 0, 2, 1])
    expected = np.array([[1, 1, 0], [0, 2, 0], [1, 1, 1]])
    np.testing.assert_array_equal(confusion_matrix(true, pred), expected)
    assert confusion_accuracy(expected) == pytest.approx(4 / 7)
    assert accuracy(true, pred) == pytest.approx(4 / 7)


def test_unknown_truth_is_ignored_and_unlabelled_prediction_is_wrong() -> None:
    true = np.array([0, -1, 1, 2])
    pred = np.array([0, 2, -1, 2])
    assert accuracy(true, pred) == pytest.approx(2 / 3)
    assert confusion_matrix(true, pred).sum() == 2
    confusion = confusion_matrix(true, pred)
    assert confusion_accuracy(confusion, n_known=3) == pytest.approx(accuracy(true, pred))
    assert confusion_accuracy(confusion) == 1.0  # over the labelled predictions only
    assert np.isnan(confusion_accuracy(np.zeros((3, 3)), n_known=0))
    assert np.isnan(accuracy(np.array([-1]), np.array([0])))


def test_random_confusion_matches_loop() -> None:
    rng = np.random.default_rng(3)
    true, pred = rng.integers(0, 3, 200), rng.integers(0, 3, 200)
    loop = np.zeros((3, 3), int)
    for t, p in zip(true, pred, strict=True):
        loop[t, p] += 1
    np.testing.assert_array_equal(confusion_matrix(true, pred), loop)


def test_precision_recall() -> None:
    conf = np.array([[8, 2, 0], [1, 3, 0], [0, 0, 0]])
    precision, recall = precision_recall(conf)
    np.testing.assert_allclose(precision[:2], [8 / 9, 3 / 5])
    np.testing.assert_allclose(recall[:2], [8 / 10, 3 / 4])
    assert np.isnan(precision[2]) and np.isnan(recall[2])


def test_hallway_average_is_not_pooled() -> None:
    small = (np.array([0]), np.array([1]))  # 0 %
    large = (np.zeros(9, int), np.zeros(9, int))  # 100 %
    assert mean_hallway_accuracy([small, large]) == pytest.approx(0.5)


def test_size_mismatch_raises() -> None:
    with pytest.raises(ValueError, match="differ in size"):
        confusion_matrix(np.zeros(3), np.zeros(2))
