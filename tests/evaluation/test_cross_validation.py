"""Leave-one-environment-out folds: the right training data, seeds by name, jobs-independence."""

from __future__ import annotations

from collections.abc import Sequence
from functools import partial
from pathlib import Path

import numpy as np
import pytest

from romap.errors import InputError
from romap.evaluation import (
    cross_validate,
    evaluation_json,
    fold_seed,
    format_table1,
    format_table2,
    load_environments,
    summarize,
)
from romap.evaluation.plot import plot_evaluation
from romap.io.paper_format import format_paper_map
from romap.segment_map import SegmentMap
from tests.evaluation.synthetic import synthetic_environments


class RandomGuesser:
    """Fits nothing useful; predicts seeded random labels and records what it was trained on."""

    def __init__(self, seed: int, wrong: bool = False) -> None:
        self.seed = seed
        self.wrong = wrong

    def fit(self, maps: Sequence[SegmentMap]) -> RandomGuesser:
        self.n_train_ = sum(len(m) for m in maps)
        return self

    def predict(self, seg_map: SegmentMap) -> np.ndarray:
        if self.wrong:
            return (seg_map.true_labels + 1) % 3
        rng = np.random.default_rng([self.seed, len(seg_map)])
        return rng.integers(0, 3, len(seg_map))


class Oracle:
    def __init__(self, seed: int) -> None:
        self.seed = seed

    def fit(self, maps: Sequence[SegmentMap]) -> Oracle:
        return self

    def predict(self, seg_map: SegmentMap) -> SegmentMap:
        out = seg_map.copy()
        out.labels = seg_map.true_labels.copy()
        return out


def test_fold_seed_depends_on_name_repeat_and_base() -> None:
    assert fold_seed(0, 0, "a") == fold_seed(0, 0, "a")
    assert len({fold_seed(0, 0, "a"), fold_seed(0, 1, "a"), fold_seed(0, 0, "b"),
                fold_seed(1, 0, "a")}) == 4


def test_oracle_and_always_wrong() -> None:
    envs = synthetic_environments(3)
    methods = {"oracle": Oracle, "wrong": partial(RandomGuesser, wrong=True)}
    result = cross_validate(methods, envs)
    oracle, wrong = summarize(result, "oracle"), summarize(result, "wrong")
    assert oracle.pooled_accuracy == 1.0
    assert wrong.pooled_accuracy == 0.0
    total = sum(e.n_segments for e in envs)
    assert oracle.confusion.sum() == total
    np.testing.assert_array_equal(np.diag(wrong.confusion), 0)
    assert [f.fold for f in result.of("oracle")] == ["e0", "e1", "e2"]


def test_jobs_do_not_change_results_and_repeats_differ() -> None:
    envs = synthetic_environments(3)
    serial = cross_validate({"rand": RandomGuesser}, envs, n_repeats=2, base_seed=5, jobs=1)
    parallel = cross_validate({"rand": RandomGuesser}, envs, n_repeats=2, base_seed=5, jobs=2)
    for a, b in zip(serial.folds, parallel.folds, strict=True):
        assert (a.fold, a.repeat, a.seed) == (b.fold, b.repeat, b.seed)
        for pa, pb in zip(a.predicted, b.predicted, strict=True):
            np.testing.assert_array_equal(pa, pb)
    summary = summarize(serial, "rand")
    assert summary.pooled_per_repeat[0] != summary.pooled_per_repeat[1]
    assert summary.pooled_accuracy_std > 0


def test_reports_and_plot(tmp_path: Path) -> None:
    envs = synthetic_environments(3)
    result = cross_validate({"oracle": Oracle, "rand": RandomGuesser}, envs, n_repeats=2)
    summaries = [summarize(result, m) for m in result.methods]
    table1 = format_table1(summaries, n_repeats=2)
    assert "100.0%" in table1 and "pooled" in table1 and "e2" in table1
    table2 = format_table2(summaries[0])
    assert "precision" in table2 and "Wall" in table2
    assert "repeat" not in table2.splitlines()[0]
    title = format_table2(summaries[0], n_repeats=2, seed=7).splitlines()[0]
    assert title.startswith("Table 2 [oracle]: confusion counts of repeat 1 of 2 (--seed 7) over")
    doc = evaluation_json(summaries[:1], summaries[1:], {"seeds": 2})
    assert doc["feature_sets"]["oracle"]["pooled_accuracy"] == 1.0
    assert set(doc["baselines"]["rand"]["per_environment"]) == {"e0", "e1", "e2"}
    assert len(doc["baselines"]["rand"]["confusion"]) == 3
    png = tmp_path / "eval.png"
    plot_evaluation(summaries, png)
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    with pytest.raises(InputError, match="unknown picture extension"):
        plot_evaluation(summaries, tmp_path / "eval.txt")


def test_load_environments_from_folder(tmp_path: Path) -> None:
    envs = synthetic_environments(2, hallways=1)
    for env in envs:
        (tmp_path / f"{env.name}.map").write_text(format_paper_map(env.hallways[0]))
    loaded = load_environments(tmp_path)
    assert [e.name for e in loaded] == ["e0", "e1"]
    assert loaded[0].n_segments == envs[0].n_segments


def test_load_environments_errors(tmp_path: Path) -> None:
    with pytest.raises(InputError, match="no such directory"):
        load_environments(tmp_path / "missing")
    with pytest.raises(InputError, match="at least 2"):
        load_environments(tmp_path)
    (tmp_path / "a.map").write_text("L0_0:  (0,0) -- (1,0) W\n")
    (tmp_path / "b.map").write_text("L0_0:  (0,0) -- (1,0)\n")
    with pytest.raises(InputError, match="no true label"):
        load_environments(tmp_path)


def test_shared_maps_load(segments_dir: Path) -> None:
    envs = load_environments(segments_dir)
    assert [e.name for e in envs] == ["a", "l", "n", "u"]
    assert sum(e.n_segments for e in envs) == 374
