"""Per-segment baseline classifiers on local geometric features (no relations between labels).

What a practitioner would try instead of an RO-Map: scikit-learn's gradient boosting or a
logistic regression on :func:`~romap.baselines.geometric_features.segment_features`, and the
majority class. scikit-learn is an optional extra (``pip install romap[baselines]``); it is
imported only when a classifier is fitted, with a clear :class:`RomapError` when missing.

Hyper-parameters are fixed here, never tuned on test environments:

* gradient boosting: 200 trees of depth 3, learning rate 0.05, subsample 0.8 (seeded);
* logistic regression: standardised features, L2 penalty C = 1.0, multinomial, lbfgs.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace
from typing import Any

import numpy as np

from romap.baselines.geometric_features import segment_features
from romap.errors import RomapError
from romap.labels import N_LABELS
from romap.segment_map import SegmentMap

KINDS = ("gradient_boosting", "logistic_regression")


def sklearn_available() -> bool:
    """True when scikit-learn can be imported."""
    try:
        import sklearn  # noqa: F401, PLC0415
    except ImportError:
        return False
    return True


def _training_data(maps: Sequence[SegmentMap]) -> tuple[np.ndarray, np.ndarray]:
    if not maps:
        msg = "cannot fit a baseline on zero maps"
        raise RomapError(msg)
    x = np.concatenate([segment_features(m) for m in maps])
    y = np.concatenate([m.true_labels for m in maps]).astype(np.int64)
    known = y >= 0
    if not np.any(known):
        msg = "training maps have no labelled segment"
        raise RomapError(msg)
    return x[known], y[known]


def _with_prediction(seg_map: SegmentMap, proba: np.ndarray) -> SegmentMap:
    labels = np.argmax(proba, axis=1).astype(np.int8) if len(proba) else np.zeros(0, np.int8)
    return replace(seg_map.copy(), labels=labels, marginals=proba)


class SegmentClassifier:
    """A scikit-learn classifier of single segments from their geometric features.

    Args:
        kind: ``"gradient_boosting"`` or ``"logistic_regression"``.
        seed: random seed of the classifier (gradient boosting subsamples).
    """

    def __init__(self, kind: str = "gradient_boosting", seed: int = 0) -> None:
        self.kind = kind
        self.seed = seed

    def _make(self) -> Any:  # a scikit-learn classifier (optional dependency)
        if self.kind not in KINDS:
            msg = f"unknown baseline {self.kind!r}, expected one of {', '.join(KINDS)}"
            raise RomapError(msg)
        try:
            from sklearn.ensemble import GradientBoostingClassifier  # noqa: PLC0415
            from sklearn.linear_model import LogisticRegression  # noqa: PLC0415
            from sklearn.pipeline import make_pipeline  # noqa: PLC0415
            from sklearn.preprocessing import StandardScaler  # noqa: PLC0415
        except ImportError as err:
            msg = "baselines need scikit-learn: pip install 'romap[baselines]'"
            raise RomapError(msg) from err
        if self.kind == "gradient_boosting":
            return GradientBoostingClassifier(n_estimators=200, max_depth=3, learning_rate=0.05,
                                              subsample=0.8, random_state=self.seed)
        return make_pipeline(StandardScaler(), LogisticRegression(C=1.0, max_iter=2000))

    def fit(self, maps: Sequence[SegmentMap]) -> SegmentClassifier:
        """Fit on the labelled segments of ``maps``; returns self."""
        x, y = _training_data(maps)
        self.classes_ = np.unique(y)
        self.model_ = self._make()
        self.model_.fit(x, y)
        return self

    def predict_proba(self, seg_map: SegmentMap) -> np.ndarray:
        """(N, 3) class probabilities (zero for classes never seen in training)."""
        if not hasattr(self, "model_"):
            msg = "baseline classifier is not fitted; call fit(maps) first"
            raise RomapError(msg)
        proba = np.zeros((len(seg_map), N_LABELS))
        if len(seg_map):
            proba[:, self.classes_] = self.model_.predict_proba(segment_features(seg_map))
        return proba

    def predict(self, seg_map: SegmentMap) -> SegmentMap:
        """A copy of ``seg_map`` with ``labels`` and ``marginals`` set."""
        return _with_prediction(seg_map, self.predict_proba(seg_map))


class MajorityClassifier:
    """Labels every segment with the most frequent training label (a floor for accuracy)."""

    def __init__(self, seed: int = 0) -> None:
        self.seed = seed

    def fit(self, maps: Sequence[SegmentMap]) -> MajorityClassifier:
        _, y = _training_data(maps)
        counts = np.bincount(y, minlength=N_LABELS)
        self.prior_ = counts / counts.sum()
        return self

    def predict_proba(self, seg_map: SegmentMap) -> np.ndarray:
        if not hasattr(self, "prior_"):
            msg = "majority classifier is not fitted; call fit(maps) first"
            raise RomapError(msg)
        return np.tile(self.prior_, (len(seg_map), 1))

    def predict(self, seg_map: SegmentMap) -> SegmentMap:
        return _with_prediction(seg_map, self.predict_proba(seg_map))
