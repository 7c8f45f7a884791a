"""Nested selection: the choice is made inside the training environments only."""

from __future__ import annotations

from collections.abc import Sequence
from functools import partial

import numpy as np
import pytest

from romap.errors import RomapError
from romap.evaluation import cross_validate, summarize
from romap.evaluation.nested import NestedSelection, group_by_source, nested_factory
from romap.segment_map import SegmentMap
from tests.evaluation.synthetic import synthetic_environments


class Fixed:
    """Predicts the true labels of every segment except a fraction ``miss`` (deterministic)."""

    def __init__(self, miss: float, seed: int = 0) -> None:
        self.miss = miss
        self.seed = seed

    def fit(self, maps: Sequence[SegmentMap]) -> Fixed:
        self.n_fit_ = len(maps)
        return self

    def predict(self, seg_map: SegmentMap) -> np.ndarray:
        labels = seg_map.true_labels.copy()
        wrong = np.arange(len(labels)) < int(self.miss * len(labels))
        labels[wrong] = (labels[wrong] + 1) % 3
        return labels


def _sourced(n: int = 3) -> list:
    envs = synthetic_environments(n, hallways=2)
    for env in envs:
        for h in env.hallways:
            h.source = f"{env.name}.map"
    return envs


def test_group_by_source() -> None:
    envs = _sourced()
    maps = [h for e in envs for h in e.hallways]
    groups = group_by_source(maps)
    assert [g.name for g in groups] == ["e0.map", "e1.map", "e2.map"]
    assert all(len(g.hallways) == 2 for g in groups)


def test_picks_the_better_candidate_and_refits_on_all() -> None:
    envs = _sourced()
    maps = [h for e in envs for h in e.hallways]
    selector = NestedSelection([("bad", partial(Fixed, 0.5)), ("good", partial(Fixed, 0.1))])
    selector.fit(maps)
    assert selector.chosen_ == "good"
    assert selector.inner_scores_["good"] > selector.inner_scores_["bad"]
    assert selector.estimator_.n_fit_ == len(maps)
    ties = NestedSelection([("first", partial(Fixed, 0.2)), ("second", partial(Fixed, 0.2))])
    assert ties.fit(maps).chosen_ == "first"


def test_outer_cv_records_choice_per_fold() -> None:
    envs = _sourced(3)
    factory = nested_factory([("bad", partial(Fixed, 0.5)), ("good", partial(Fixed, 0.0))])
    result = cross_validate({"nested": factory}, envs)
    summary = summarize(result, "nested")
    assert summary.pooled_accuracy == 1.0
    assert summary.chosen == {"e0": ["good"], "e1": ["good"], "e2": ["good"]}
    assert summary.to_json()["chosen_per_fold"]["e1"] == ["good"]


def test_refuses_to_choose_without_two_training_environments() -> None:
    maps = [h for e in _sourced(3)[:1] for h in e.hallways]
    selector = NestedSelection([("bad", partial(Fixed, 0.5)), ("good", partial(Fixed, 0.1))])
    with pytest.raises(RomapError) as info:
        selector.fit(maps)
    assert str(info.value) == ("nested selection needs training maps from at least 2 "
                               "environments (distinct sources) to validate on, got 1")
    single = NestedSelection([("only", partial(Fixed, 0.1))]).fit(maps)  # nothing to choose
    assert single.chosen_ == "only"
