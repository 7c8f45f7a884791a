"""Hyper-parameter choice by nested validation inside the training environments only.

:class:`NestedSelection` is itself an estimator: ``fit(maps)`` groups the training hallways
into environments by their ``source`` file, runs leave-one-environment-out cross-validation of
every candidate on those environments alone, keeps the candidate with the best pooled accuracy
(ties: the first), and refits it on all the training maps. With several candidates it refuses
maps from fewer than two environments (nothing to validate on). Used as a method of the outer
cross-validation, the held-out environment never influences the choice.
"""

from __future__ import annotations

from collections.abc import Sequence
from functools import partial
from typing import cast

from romap.errors import RomapError
from romap.evaluation.cross_validation import (
    Environment,
    Estimator,
    EstimatorFactory,
    cross_validate,
)
from romap.evaluation.summary import summarize
from romap.segment_map import SegmentMap


def group_by_source(maps: Sequence[SegmentMap]) -> list[Environment]:
    """Hallways grouped into environments by ``source`` (first-seen order)."""
    groups: dict[str, list[SegmentMap]] = {}
    for m in maps:
        groups.setdefault(m.source or "<memory>", []).append(m)
    return [Environment(name, tuple(h)) for name, h in groups.items()]


class NestedSelection:
    """Choose among candidate estimators by inner leave-one-environment-out CV.

    Args:
        candidates: ``(name, factory)`` pairs, factories ``seed -> estimator``.
        seed: seed of the inner folds and of the refitted estimator.
    """

    def __init__(self, candidates: Sequence[tuple[str, EstimatorFactory]], seed: int = 0) -> None:
        self.candidates = list(candidates)
        self.seed = seed

    def fit(self, maps: Sequence[SegmentMap]) -> NestedSelection:
        """Pick the best candidate on the inner folds of ``maps`` and refit it on all of them."""
        environments = group_by_source(maps)
        self.inner_scores_: dict[str, float] = {}
        if len(self.candidates) > 1 and len(environments) < 2:
            msg = (f"nested selection needs training maps from at least 2 environments "
                   f"(distinct sources) to validate on, got {len(environments)}")
            raise RomapError(msg)
        if len(self.candidates) > 1:
            inner = cross_validate(dict(self.candidates), environments, base_seed=self.seed)
            self.inner_scores_ = {name: summarize(inner, name).pooled_accuracy
                                  for name, _ in self.candidates}
            best = max(self.inner_scores_.values())
            chosen = next(n for n, _ in self.candidates if self.inner_scores_[n] == best)
        else:
            chosen = self.candidates[0][0]
        self.chosen_ = chosen
        self.estimator_: Estimator = dict(self.candidates)[chosen](self.seed)
        self.estimator_.fit(maps)
        return self

    def predict(self, seg_map: SegmentMap) -> SegmentMap | object:
        """The chosen, refitted estimator's prediction."""
        return self.estimator_.predict(seg_map)


def _nested(candidates: tuple[tuple[str, EstimatorFactory], ...], seed: int) -> NestedSelection:
    return NestedSelection(candidates, seed)


def nested_factory(candidates: Sequence[tuple[str, EstimatorFactory]]) -> EstimatorFactory:
    """A picklable factory of :class:`NestedSelection` over ``candidates``."""
    return cast(EstimatorFactory, partial(_nested, tuple(candidates)))
