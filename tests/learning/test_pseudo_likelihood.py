"""Pseudo-likelihood: value against direct conditionals, gradient against finite differences,
and the fitted optimum (bounds, KKT conditions)."""

from __future__ import annotations

import numpy as np
import pytest

from romap.learning.pseudo_likelihood import PseudoLikelihoodData, fit_pseudo_likelihood, objective
from romap.model import LabelView, build_instances
from tests.model.factories import fitted_model, synthetic_map


def _setup(features: str = "all", seed: int = 0):
    rng = np.random.default_rng(seed)
    model = fitted_model(features, seed=seed)
    maps = [synthetic_map(rng, 15), synthetic_map(rng, 10, n_hallways=2)]
    return model, maps, PseudoLikelihoodData.from_maps(model, maps)


def test_value_is_sum_of_negative_log_conditionals() -> None:
    model, maps, data = _setup()
    sigma = 2.0
    want = float(model.weights @ model.weights) / (2 * sigma**2)
    for seg_map in maps:
        for inst in build_instances(seg_map):
            view = LabelView.create(inst, seg_map.true_labels[inst.index])
            for k in range(inst.n):
                want -= np.log(model.conditional_proba(view, k)[view.labels[k]])
    value, _ = objective(model.weights, data, sigma)
    assert value == pytest.approx(want, rel=1e-10)


@pytest.mark.parametrize("features",
                         ["lengths+neighbors", "all", "rows", "all_u", "all_ud", "all_udr"])
def test_gradient_matches_finite_differences(features: str) -> None:
    model, _, data = _setup(features, seed=1)
    rng = np.random.default_rng(2)
    w = rng.normal(0, 0.5, model.n_features)
    _, grad = objective(w, data, 1.5)
    h = 1e-6
    for j in range(model.n_features):
        e = np.zeros_like(w)
        e[j] = h
        numeric = (objective(w + e, data, 1.5)[0] - objective(w - e, data, 1.5)[0]) / (2 * h)
        assert grad[j] == pytest.approx(numeric, rel=1e-5, abs=1e-5), model.feature_names[j]


def test_fit_reaches_a_bounded_optimum() -> None:
    model, maps, data = _setup(seed=3)
    w = fit_pseudo_likelihood(model, maps, sigma=3.0)
    mask = model.log_likelihood_mask()
    assert np.all(w[mask] >= 0)
    value, grad = objective(w, data, 3.0)
    assert value < objective(model.initial_weights(), data, 3.0)[0]
    free = ~mask | (w > 1e-8)
    assert np.all(np.abs(grad[free]) < 1e-3)
    assert np.all(grad[~free] > -1e-3)  # at the bound the gradient points outward


def test_fit_leaves_model_unchanged_and_is_deterministic() -> None:
    model, maps, _ = _setup(seed=4)
    before = model.weights.copy()
    a = fit_pseudo_likelihood(model, maps)
    b = fit_pseudo_likelihood(model, maps)
    np.testing.assert_array_equal(model.weights, before)
    np.testing.assert_array_equal(a, b)


def test_stronger_prior_shrinks_weights() -> None:
    model, maps, _ = _setup(seed=5)
    loose = fit_pseudo_likelihood(model, maps, sigma=10.0)
    tight = fit_pseudo_likelihood(model, maps, sigma=0.1)
    assert np.linalg.norm(tight) < np.linalg.norm(loose)
