"""Geometric features against hand-computed values; baseline classifiers learn a clear signal."""

from __future__ import annotations

import numpy as np
import pytest

from romap.baselines import (
    FEATURE_NAMES,
    MajorityClassifier,
    SegmentClassifier,
    segment_features,
    sklearn_available,
)
from romap.errors import RomapError
from romap.hallways.frames import assign_hallway_frames
from romap.labels import Label
from romap.segment_map import HallwayFrame, SegmentMap
from tests.evaluation.synthetic import synthetic_hallway

COL = {name: k for k, name in enumerate(FEATURE_NAMES)}


def _frame_map(starts: list, ends: list) -> SegmentMap:
    seg_map = SegmentMap.from_arrays(np.asarray(starts, float), np.asarray(ends, float))
    seg_map.frames = {0: HallwayFrame((0.0, 0.0), (1.0, 0.0), 2.0)}
    return seg_map


def test_features_by_hand() -> None:
    seg_map = _frame_map([(0, 1), (2.1, 1.1), (1.0, 0.0)], [(2, 1), (3.0, 1.1), (1.0, 0.3)])
    f = segment_features(seg_map)
    np.testing.assert_allclose(f[:, COL["log_length"]], np.log([2.0, 0.9, 0.3]))
    np.testing.assert_allclose(f[:, COL["axis_angle"]], [0, 0, np.pi / 2], atol=1e-12)
    np.testing.assert_allclose(f[:, COL["offset_ratio"]], [1.0, 1.1, 0.15])
    np.testing.assert_allclose(f[:, COL["side_offset"]], [0.0, 0.1, -0.85])
    np.testing.assert_allclose(f[:, COL["depth"]], [0, 0, 0.3], atol=1e-12)
    # endpoint (2,1) to (2.1,1.1): 0.1414; segment 2's endpoints are 1.0 from (0,1)/(2,1)
    np.testing.assert_allclose(f[:, COL["nearest_endpoint"]],
                               [np.hypot(0.1, 0.1), np.hypot(0.1, 0.1), np.hypot(1.0, 0.7)])
    np.testing.assert_array_equal(f[:, COL["n_neighbours"]], [1, 1, 0])
    # local offset: wall 0 vs door 1 on the same side (both parallel, within the window)
    np.testing.assert_allclose(f[:2, COL["local_offset"]], [-0.1, 0.1])
    assert f[2, COL["local_offset"]] == pytest.approx(f[2, COL["side_offset"]])


def test_features_finite_single_segment_and_estimated_frame() -> None:
    one = SegmentMap.from_arrays([[0.0, 0.0]], [[1.0, 0.0]])
    f = segment_features(one)
    assert f.shape == (1, len(FEATURE_NAMES)) and np.all(np.isfinite(f))
    hall = synthetic_hallway(np.random.default_rng(0))
    hall.frames = {}
    assert np.all(np.isfinite(segment_features(hall)))
    assert segment_features(SegmentMap.from_arrays(np.zeros((0, 2)), np.zeros((0, 2)))).shape \
        == (0, len(FEATURE_NAMES))


def test_features_ignore_labels() -> None:
    hall = synthetic_hallway(np.random.default_rng(1))
    shuffled = hall.copy()
    shuffled.true_labels = np.zeros(len(hall), np.int8)
    np.testing.assert_array_equal(segment_features(hall), segment_features(shuffled))


@pytest.mark.skipif(not sklearn_available(), reason="scikit-learn (extra 'baselines') missing")
@pytest.mark.parametrize("kind", ["gradient_boosting", "logistic_regression"])
def test_classifiers_learn_synthetic_hallways(kind: str) -> None:
    rng = np.random.default_rng(2)
    train = [synthetic_hallway(rng) for _ in range(6)]
    test = synthetic_hallway(rng)
    model = SegmentClassifier(kind, seed=0).fit(train)
    pred = model.predict(test)
    assert np.mean(pred.labels == test.true_labels) >= 0.9
    np.testing.assert_allclose(pred.marginals.sum(axis=1), 1.0)
    again = SegmentClassifier(kind, seed=0).fit(train).predict(test)
    np.testing.assert_array_equal(pred.marginals, again.marginals)


@pytest.mark.skipif(not sklearn_available(), reason="scikit-learn (extra 'baselines') missing")
def test_unseen_class_gets_zero_probability() -> None:
    hall = synthetic_hallway(np.random.default_rng(4), n_others=0)
    proba = SegmentClassifier("logistic_regression").fit([hall]).predict_proba(hall)
    np.testing.assert_array_equal(proba[:, Label.OTHER], 0.0)


def test_errors_and_majority() -> None:
    hall = synthetic_hallway(np.random.default_rng(5))
    with pytest.raises(RomapError, match="not fitted"):
        SegmentClassifier().predict(hall)
    with pytest.raises(RomapError, match="unknown baseline"):
        SegmentClassifier("svm").fit([hall])
    with pytest.raises(RomapError, match="zero maps"):
        MajorityClassifier().fit([])
    pred = MajorityClassifier().fit([hall]).predict(hall)
    assert np.all(pred.labels == Label.WALL)


def test_frames_are_used_when_present() -> None:
    hall = synthetic_hallway(np.random.default_rng(6))
    rotated = hall.copy()
    c, s = np.cos(0.7), np.sin(0.7)
    rot = np.array([[c, -s], [s, c]])
    rotated.starts, rotated.ends = hall.starts @ rot.T, hall.ends @ rot.T
    rotated.frames = {}
    rotated = assign_hallway_frames(rotated)
    np.testing.assert_allclose(segment_features(rotated), segment_features(hall), atol=1e-6)


def test_missing_sklearn_is_a_clear_error(monkeypatch: pytest.MonkeyPatch) -> None:
    import sys  # noqa: PLC0415

    for name in [m for m in sys.modules if m == "sklearn" or m.startswith("sklearn.")]:
        monkeypatch.delitem(sys.modules, name)
    monkeypatch.setitem(sys.modules, "sklearn", None)
    assert not sklearn_available()
    with pytest.raises(RomapError, match="pip install 'romap\\[baselines\\]'"):
        SegmentClassifier().fit([synthetic_hallway(np.random.default_rng(0))])
