"""Per-segment baselines on local geometric features, evaluated beside the RO-Map."""

from romap.baselines.classifiers import (
    KINDS,
    MajorityClassifier,
    SegmentClassifier,
    sklearn_available,
)
from romap.baselines.geometric_features import FEATURE_NAMES, segment_features

__all__ = ["FEATURE_NAMES", "KINDS", "MajorityClassifier", "SegmentClassifier",
           "segment_features", "sklearn_available"]
