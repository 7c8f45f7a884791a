"""Learning from partial labels: imputation, the known-rows pseudo-likelihood, the Labeler hook."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from romap.cli import main
from romap.errors import RomapError
from romap.io import write_map
from romap.labeler import Labeler
from romap.labels import UNLABELLED, Label
from romap.learning.partial import fit_partial, fit_weights, impute_labels, is_partial
from romap.learning.pseudo_likelihood import PseudoLikelihoodData, fit_pseudo_likelihood, objective
from romap.learning.training import make_labeler
from romap.model import RomapModel
from romap.model.instance import build_instances
from romap.model.view import LabelView
from romap.segment_map import SegmentMap
from tests.evaluation.synthetic import synthetic_hallway


@pytest.fixture(scope="module")
def train_maps() -> list[SegmentMap]:
    rng = np.random.default_rng(3)
    return [synthetic_hallway(rng) for _ in range(4)]


@pytest.fixture(scope="module")
def fitted(train_maps: list[SegmentMap]) -> RomapModel:
    return Labeler(sigma=1.0).fit(train_maps).model_


def hide(seg_map: SegmentMap, keep: np.ndarray) -> SegmentMap:
    """A copy whose true labels are known only at ``keep``."""
    out = seg_map.copy()
    mask = np.zeros(len(out), dtype=bool)
    mask[keep] = True
    out.true_labels[~mask] = UNLABELLED
    return out


def test_impute_keeps_known_labels_and_is_a_conditional_mode(fitted: RomapModel) -> None:
    test = synthetic_hallway(np.random.default_rng(11))
    part = hide(test, [0, 3, 5])
    labels = impute_labels(fitted, part, seed=1)
    known = part.true_labels >= 0
    np.testing.assert_array_equal(labels[known], part.true_labels[known])
    assert np.all((labels >= 0) & (labels < 3))
    # ICM fixed point: every unknown label is the argmax of its conditional given all others
    for inst in build_instances(part):
        view = LabelView.create(inst, labels[inst.index])
        for k in np.flatnonzero(~known[inst.index]):
            assert labels[inst.index[k]] == np.argmax(fitted.conditional_proba(view, int(k)))


def test_impute_is_reproducible(fitted: RomapModel) -> None:
    part = hide(synthetic_hallway(np.random.default_rng(12)), [1, 2])
    a = impute_labels(fitted, part, seed=4)
    b = impute_labels(fitted, part, seed=4)
    np.testing.assert_array_equal(a, b)


def test_fully_known_maps_give_the_ordinary_fit(train_maps: list[SegmentMap]) -> None:
    model = fit_partial("all", train_maps, sigma=1.0, start=None)
    reference = RomapModel.from_feature_set("all").fit_submodels(train_maps)
    np.testing.assert_allclose(model.weights,
                               fit_pseudo_likelihood(reference, train_maps, sigma=1.0),
                               rtol=1e-6, atol=1e-6)


def test_weights_use_only_the_known_rows(fitted: RomapModel) -> None:
    """The fitted weights are the stationary point of the pseudo-likelihood built by hand from
    the conditionals of the known segments alone (neighbours at their imputed labels)."""
    completed = synthetic_hallway(np.random.default_rng(13))
    known = np.zeros(len(completed), dtype=bool)
    known[[0, 2, 4, 6, 7]] = True
    w = fit_weights(fitted, [], [completed], [known], sigma=1.0)
    rows, truth = [], []
    for inst in build_instances(completed):
        view = LabelView.create(inst, completed.true_labels[inst.index])
        for k in range(inst.n):
            if known[inst.index[k]]:
                rows.append(fitted.conditional_local(view, k))
                truth.append(int(view.labels[k]))
    data = PseudoLikelihoodData(np.asarray(rows), np.asarray(truth))
    _, grad = objective(w, data, 1.0)
    lower = np.array([b[0] if b[0] is not None else -np.inf for b in fitted.weight_bounds()])
    free = w > lower + 1e-8
    scale = max(1.0, float(np.abs(grad).max()))
    assert np.all(np.abs(grad[free]) < 1e-3 * scale)
    assert np.all(grad[~free] > -1e-3 * scale)  # at a bound the gradient pushes outward


def test_partial_labels_teach_wide_doors(train_maps: list[SegmentMap]) -> None:
    """Doors twice as wide as in training: labelling three of them fixes most of the rest."""
    rng = np.random.default_rng(21)
    test = synthetic_hallway(rng, n_doors=6)
    door = test.true_labels == Label.DOOR
    test.ends[door] = test.starts[door] + 2.2 * (test.ends[door] - test.starts[door])
    base = Labeler(sigma=1.0, n_sweeps=300, burn_in=100).fit(train_maps)
    before = base.predict(test).labels[door]
    taught = np.flatnonzero(door)[:3]
    learner = Labeler(sigma=1.0, n_sweeps=300, burn_in=100).fit([*train_maps, hide(test, taught)])
    rest = door.copy()
    rest[taught] = False
    after = learner.predict(test).labels
    assert np.mean(before == Label.DOOR) < 0.5
    assert np.mean(after[rest] == Label.DOOR) > np.mean(before[rest[door]] == Label.DOOR) + 0.3


def test_from_model_start(fitted: RomapModel) -> None:
    test = synthetic_hallway(np.random.default_rng(14))
    part = hide(test, np.arange(0, len(test), 2))
    assert is_partial(part)
    learner = Labeler(sigma=1.0, seed=2).fit([part], start=fitted)
    again = Labeler(sigma=1.0, seed=2).fit([part], start=fitted)
    np.testing.assert_array_equal(learner.weights_, again.weights_)
    assert learner.feature_names_ == fitted.feature_names


def test_partial_errors(fitted: RomapModel, train_maps: list[SegmentMap]) -> None:
    part = hide(train_maps[0], [0])
    with pytest.raises(RomapError, match="needs a starting model"):
        Labeler().fit([part])
    with pytest.raises(RomapError, match="no segment with a true label"):
        Labeler().fit([hide(train_maps[0], []), train_maps[1]])
    with pytest.raises(RomapError, match="MCMC learning needs fully labelled"):
        make_labeler("all", method="mcmc").fit([part, train_maps[1]])


def test_train_command_partial_from_default(tmp_path: Path,
                                            capsys: pytest.CaptureFixture[str]) -> None:
    test = synthetic_hallway(np.random.default_rng(15))
    write_map(hide(test, [0, 1, 2, 3]), tmp_path / "mine.json")
    out = tmp_path / "m.json"
    assert main(["train", str(tmp_path / "mine.json"), "--from-model", "default",
                 "--out", str(out), "-q"]) == 0
    assert "(4 with a true label)" in capsys.readouterr().out
    assert Labeler.load(out).predict(test).labels.shape == (len(test),)
    assert main(["train", str(tmp_path / "mine.json"), "--out", str(out), "-q"]) == 1
    err = capsys.readouterr().err
    assert "needs a starting model" in err and err.count("\n") == 1
