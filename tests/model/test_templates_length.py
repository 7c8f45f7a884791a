"""The Door length mixture that admits double-width doors (``length_d``)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from romap.labeler import Labeler
from romap.model import LabelView, RomapModel, build_instances
from romap.model.submodels import Gaussian
from romap.model.templates_length import (
    DOUBLE_SHARE,
    SegmentLengthDouble,
    fit_single_width,
    mixture_logpdf,
)
from tests.model.factories import fitted_model, synthetic_map


def test_mixture_density_is_the_weighted_sum_of_two_gaussians() -> None:
    g, x = Gaussian(-0.1, 0.12), np.linspace(-1.0, 1.5, 11)
    want = [math.log(0.8 * math.exp(g.logpdf(v)) + 0.2 * math.exp(g.logpdf(v - math.log(2))))
            for v in x]
    np.testing.assert_allclose(mixture_logpdf(x, g, 0.2), want, rtol=1e-12)
    # it integrates to one (trapezoid on a fine grid)
    grid = np.linspace(-3, 3, 60001)
    assert np.trapezoid(np.exp(mixture_logpdf(grid, g, 0.2)), grid) == pytest.approx(1, abs=1e-6)


def test_em_recovers_the_single_width_from_mixed_doors() -> None:
    rng = np.random.default_rng(0)
    single = rng.normal(math.log(0.9), 0.08, 400)
    double = rng.normal(math.log(1.8), 0.08, 100)
    g = fit_single_width(np.concatenate([single, double]), DOUBLE_SHARE, Gaussian())
    assert g.mean == pytest.approx(math.log(0.9), abs=0.02)
    assert g.std == pytest.approx(0.08, rel=0.15)
    assert fit_single_width(np.zeros(0), 0.2, Gaussian(1.0, 2.0)) == Gaussian(1.0, 2.0)


def test_a_double_width_door_costs_about_log_share_not_a_tail() -> None:
    model = fitted_model("all_ud", seed=0)
    t = model.template("length_d")
    g = t.models[1]
    single = float(mixture_logpdf(g.mean, g, t.double_share))
    double = float(mixture_logpdf(g.mean + math.log(2), g, t.double_share))
    assert single - double == pytest.approx(math.log(0.8 / 0.2), abs=0.05)
    assert float(g.logpdf(g.mean)) - float(g.logpdf(g.mean + math.log(2))) > 5


def test_table_local_and_full_agree() -> None:
    model = fitted_model("all_ud", seed=1)
    t = model.template("length_d")
    rng = np.random.default_rng(3)
    (inst,) = build_instances(synthetic_map(rng, 15))
    view = LabelView.create(inst, rng.integers(0, 3, inst.n))
    table = t.table(view)
    np.testing.assert_allclose(t.full(view), sum(t.local(view, k) for k in range(inst.n)),
                               rtol=1e-12)
    for k in range(inst.n):
        assert t.local(view, k)[view.labels[k]] == pytest.approx(table[k, view.labels[k]],
                                                                 rel=1e-12)


def test_saved_and_loaded(tmp_path) -> None:
    model = fitted_model("all_ud", seed=2)
    model.weights = np.abs(model.weights)  # a file refuses negative log-likelihood weights
    again = RomapModel.from_dict(model.to_dict())
    t = again.template("length_d")
    assert isinstance(t, SegmentLengthDouble) and t.double_share == DOUBLE_SHARE
    lab = Labeler.from_model(model)
    lab.save(tmp_path / "m.json")
    loaded = Labeler.load(tmp_path / "m.json")
    m = synthetic_map(np.random.default_rng(1), 9)
    (inst,) = build_instances(m)
    view = LabelView.create(inst, np.ones(inst.n, dtype=np.int64))
    np.testing.assert_array_equal(loaded._fitted_model().features(view), model.features(view))
