"""MCMC learning on the RO-Map model itself: exact enumeration on tiny hallways."""

from __future__ import annotations

import numpy as np
import pytest

from romap.learning.exact import exact_expectation, exact_objective, feature_table
from romap.learning.mcmc_ml import MCMCSettings, fit_mcmc
from romap.learning.ro_map_sampler import RomapChainSampler
from romap.learning.training import RomapLearner, make_labeler
from romap.model import RomapModel
from romap.segment_map import SegmentMap
from tests.evaluation.synthetic import synthetic_hallway

SIGMA = 3.0


def _tiny_maps() -> list[SegmentMap]:
    rng = np.random.default_rng(11)
    out = []
    for _ in range(2):
        hall = synthetic_hallway(rng, n_doors=1, n_others=1)
        out.append(hall.subset(np.arange(len(hall) - 6, len(hall))))  # 6 segments, both sides
    return out


@pytest.fixture(scope="module")
def tiny() -> tuple[RomapModel, list[SegmentMap], list[np.ndarray], list[np.ndarray]]:
    maps = _tiny_maps()
    rng = np.random.default_rng(12)
    model = RomapModel.from_feature_set("all")
    model.fit_submodels([synthetic_hallway(rng) for _ in range(4)])
    tables = [feature_table(lambda y, m=m: model.map_features(m, y), len(m)) for m in maps]
    truths = [model.map_features(m) for m in maps]
    return model, maps, tables, truths


def _weights(model: RomapModel) -> np.ndarray:
    return model.initial_weights() * 0.3 + np.random.default_rng(13).normal(
        0, 0.2, model.n_features)


def test_true_features_are_rows_of_the_table(tiny: tuple) -> None:
    model, maps, tables, truths = tiny
    sampler = RomapChainSampler(model, maps)
    for m, table, t, t2 in zip(maps, tables, truths, sampler.true_features(), strict=True):
        index = int(np.ravel_multi_index(tuple(m.true_labels), (3,) * len(m)))
        np.testing.assert_allclose(table[index], t, rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(t2, t)


def test_exact_gradient_matches_finite_differences(tiny: tuple) -> None:
    model, _, tables, truths = tiny
    w = _weights(model)
    _, grad = exact_objective(tables, truths, w, SIGMA)
    eps = 1e-6
    numeric = np.array([(exact_objective(tables, truths, w + eps * e, SIGMA)[0]
                         - exact_objective(tables, truths, w - eps * e, SIGMA)[0]) / (2 * eps)
                        for e in np.eye(len(w))])
    np.testing.assert_allclose(grad, numeric, rtol=1e-5, atol=1e-6)


def test_mcmc_gradient_estimate_matches_exact(tiny: tuple) -> None:
    model, maps, tables, truths = tiny
    w = _weights(model)
    sampler = RomapChainSampler(model, maps, n_chains=4)
    estimate = w / SIGMA**2
    for j, (table, t) in enumerate(zip(tables, truths, strict=True)):
        samples, state = sampler(j, w, None, burn_in=50, n_samples=1000, seed=j)
        assert samples.shape == (4000, model.n_features)
        assert state[0].shape == (4, len(maps[j]))
        expected = exact_expectation(table, w)
        spread = table.std(axis=0) + 1e-9
        # 4000 correlated samples: allow 0.05 standard deviations of each feature (seen: 0.006)
        assert np.all(np.abs(samples.mean(axis=0) - expected) <= 0.05 * spread + 1e-9)
        estimate = estimate + samples.mean(axis=0) - t
    exact = exact_objective(tables, truths, w, SIGMA)[1]
    scale = np.linalg.norm(exact)
    assert np.linalg.norm(estimate - exact) <= 0.1 * scale  # seen: 0.034


def test_persistent_state_and_determinism(tiny: tuple) -> None:
    model, maps, _, _ = tiny
    w = _weights(model)
    sampler = RomapChainSampler(model, maps, n_chains=2)
    a, state = sampler(0, w, None, burn_in=5, n_samples=10, seed=1)
    b, _ = sampler(0, w, None, burn_in=5, n_samples=10, seed=1)
    np.testing.assert_array_equal(a, b)
    c, state2 = sampler(0, w, state, burn_in=0, n_samples=10, seed=2)
    assert c.shape == a.shape and state2[0].shape == state[0].shape


def test_fit_mcmc_approaches_the_exact_optimum(tiny: tuple) -> None:
    model, maps, tables, truths = tiny
    lower = np.where(model.log_likelihood_mask(), 0.0, -np.inf)
    sampler = RomapChainSampler(model, maps, n_chains=4)
    w0 = model.initial_weights()
    settings = MCMCSettings(sigma=SIGMA, max_rounds=15, first_burn_in=20, burn_in=5,
                            n_samples=150, max_step=0.5, tol=0.0)
    result = fit_mcmc(truths, sampler, w0, settings, seed=5, lower=lower)
    assert np.all(result.weights >= lower)
    from scipy.optimize import minimize  # noqa: PLC0415

    bounds = [(None if not np.isfinite(lo) else 0.0, None) for lo in lower]
    best = minimize(lambda w: exact_objective(tables, truths, w, SIGMA), w0, jac=True,
                    method="L-BFGS-B", bounds=bounds).fun
    start = exact_objective(tables, truths, w0, SIGMA)[0]
    got = exact_objective(tables, truths, result.weights, SIGMA)[0]
    assert got - best <= 0.05 * (start - best)  # seen: 0.012


@pytest.mark.parametrize("method", ["pl", "mcmc"])
def test_learner_labels_synthetic_hallways(method: str) -> None:
    rng = np.random.default_rng(21)
    train = [synthetic_hallway(rng) for _ in range(4)]
    test = synthetic_hallway(rng)
    settings = MCMCSettings(max_rounds=3, first_burn_in=10, burn_in=5, n_samples=20)
    learner = make_labeler("all", method=method, seed=3, mcmc=settings, n_sweeps=200,
                           burn_in=50).fit(train)
    assert isinstance(learner, RomapLearner)
    pred = learner.predict(test)
    assert np.mean(pred.labels == test.true_labels) >= 0.9
    if method == "mcmc":
        assert learner.mcmc_result_ is not None and learner.mcmc_result_.rounds == 3
        again = make_labeler("all", method=method, seed=3, mcmc=settings, n_sweeps=200,
                             burn_in=50).fit(train)
        np.testing.assert_array_equal(learner.weights_, again.weights_)
    else:
        assert learner.mcmc_result_ is None


def test_unknown_method() -> None:
    from romap.errors import RomapError  # noqa: PLC0415

    with pytest.raises(RomapError, match="unknown learning method"):
        RomapLearner(method="em").fit([synthetic_hallway(np.random.default_rng(0))])
