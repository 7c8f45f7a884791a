"""MCMC maximum likelihood against exact enumeration on a tiny chain model."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import minimize

from romap.learning.exact import (
    all_labellings,
    exact_expectation,
    exact_objective,
    feature_table,
)
from romap.learning.mcmc_ml import MCMCSettings, ess_fraction, fit_mcmc, surrogate
from tests.learning.toy_model import K, ToyChain

SIGMA = 1.5


def _maps() -> list[tuple[ToyChain, np.ndarray]]:
    rng = np.random.default_rng(0)
    out = []
    for n in (4, 5):
        model = ToyChain(rng.normal(size=n))
        truth = rng.integers(0, 3, n)
        out.append((model, truth))
    return out


def _tables() -> tuple[list[np.ndarray], list[np.ndarray]]:
    maps = _maps()
    return ([feature_table(m.features, m.n) for m, _ in maps],
            [m.features(y) for m, y in maps])


def _exact_minimum() -> np.ndarray:
    tables, truths = _tables()
    res = minimize(lambda w: exact_objective(tables, truths, w, SIGMA), np.zeros(K), jac=True,
                   method="L-BFGS-B", options={"gtol": 1e-10})
    return res.x


def test_all_labellings() -> None:
    ys = all_labellings(3)
    assert ys.shape == (27, 3)
    assert len({tuple(y) for y in ys}) == 27
    with pytest.raises(ValueError, match="labellings"):
        all_labellings(11)


def test_exact_gradient_matches_finite_differences() -> None:
    tables, truths = _tables()
    rng = np.random.default_rng(1)
    for _ in range(3):
        w = rng.normal(size=K)
        _, grad = exact_objective(tables, truths, w, SIGMA)
        eps = 1e-6
        numeric = np.array([
            (exact_objective(tables, truths, w + eps * e, SIGMA)[0]
             - exact_objective(tables, truths, w - eps * e, SIGMA)[0]) / (2 * eps)
            for e in np.eye(K)])
        np.testing.assert_allclose(grad, numeric, rtol=1e-6, atol=1e-7)


def test_surrogate_gradient_and_exactness_with_full_table() -> None:
    """With the whole table as 'samples' weighted exactly, the surrogate is the exact L."""
    tables, truths = _tables()
    rng = np.random.default_rng(2)
    w_ref = np.zeros(K)  # uniform distribution: the table rows are equally likely samples
    diffs = [table - t for table, t in zip(tables, truths, strict=True)]
    for _ in range(3):
        w = rng.normal(size=K)
        value, grad = surrogate(w, w_ref, diffs, SIGMA)
        exact_value, exact_grad = exact_objective(tables, truths, w, SIGMA)
        base = exact_objective(tables, truths, w_ref, SIGMA)[0] - float(w_ref @ w_ref) / (
            2 * SIGMA**2)
        assert value == pytest.approx(exact_value - base, rel=1e-10, abs=1e-10)
        np.testing.assert_allclose(grad, exact_grad, rtol=1e-10, atol=1e-10)
    assert ess_fraction(w_ref, w_ref, diffs) == pytest.approx(1.0)
    assert ess_fraction(np.full(K, 3.0), w_ref, diffs) < 0.5


def test_mcmc_gradient_estimate_matches_exact() -> None:
    maps = _maps()
    tables, truths = _tables()
    w = np.array([0.5, -0.3, 0.2, 0.4, -0.2, 0.1])
    estimate = np.zeros(K)
    for j, (model, _) in enumerate(maps):
        samples, _ = model.sample(w, None, burn_in=20, n_samples=400, seed=j)
        estimate += samples.mean(axis=0) - truths[j]
        np.testing.assert_allclose(samples.mean(axis=0), exact_expectation(tables[j], w),
                                   atol=0.15)
    estimate += w / SIGMA**2
    exact = exact_objective(tables, truths, w, SIGMA)[1]
    np.testing.assert_allclose(estimate, exact, atol=0.25)


class ExactSampler:
    """Independent draws from the exact distribution: tests the optimiser without MCMC noise
    correlation."""

    def __init__(self) -> None:
        self.tables, _ = _tables()
        self.calls = 0

    def __call__(self, j: int, weights: np.ndarray, state: object | None, *, burn_in: int,
                 n_samples: int, seed: int) -> tuple[np.ndarray, object]:
        self.calls += 1
        logits = self.tables[j] @ weights
        p = np.exp(logits - logits.max())
        rows = np.random.default_rng(seed).choice(len(p), size=n_samples, p=p / p.sum())
        return self.tables[j][rows], None


def test_fit_mcmc_reaches_exact_minimum_with_exact_samples() -> None:
    _, truths = _tables()
    settings = MCMCSettings(sigma=SIGMA, max_rounds=25, n_samples=2000, max_step=0.5,
                            tol=0.02)
    sampler = ExactSampler()
    result = fit_mcmc(truths, sampler, np.zeros(K), settings, seed=3)
    np.testing.assert_allclose(result.weights, _exact_minimum(), atol=0.05)
    assert sampler.calls == 2 * result.rounds
    assert all(h["ess"] >= settings.min_ess for h in result.history)


def test_fit_mcmc_with_gibbs_chains_and_determinism() -> None:
    maps = _maps()
    _, truths = _tables()

    def sampler(j: int, weights: np.ndarray, state: object | None, *, burn_in: int,
                n_samples: int, seed: int) -> tuple[np.ndarray, object]:
        return maps[j][0].sample(weights, state, burn_in=burn_in, n_samples=n_samples,
                                 seed=seed)

    settings = MCMCSettings(sigma=SIGMA, max_rounds=5, first_burn_in=10, burn_in=2,
                            n_samples=25, max_step=0.75, tol=0.0)
    result = fit_mcmc(truths, sampler, np.zeros(K), settings, seed=4)
    exact_w = _exact_minimum()
    tables, _ = _tables()
    start = exact_objective(tables, truths, np.zeros(K), SIGMA)[0]
    best = exact_objective(tables, truths, exact_w, SIGMA)[0]
    got = exact_objective(tables, truths, result.weights, SIGMA)[0]
    assert got - best < 0.05 * (start - best)  # seen: 0.008
    again = fit_mcmc(truths, sampler, np.zeros(K), settings, seed=4)
    np.testing.assert_array_equal(result.weights, again.weights)


def test_averaging_returns_the_mean_of_late_iterates() -> None:
    _, truths = _tables()
    settings = MCMCSettings(sigma=SIGMA, max_rounds=6, n_samples=300, max_step=0.5, tol=0.0,
                            average_from=0.5)
    result = fit_mcmc(truths, ExactSampler(), np.zeros(K), settings, seed=8)
    assert result.iterates is not None and result.iterates.shape == (7, K)
    np.testing.assert_allclose(result.weights, result.iterates[4:].mean(axis=0))
    last = fit_mcmc(truths, ExactSampler(), np.zeros(K),
                    MCMCSettings(sigma=SIGMA, max_rounds=6, n_samples=300, max_step=0.5,
                                 tol=0.0), seed=8)
    np.testing.assert_allclose(last.weights, last.iterates[-1])
    np.testing.assert_allclose(last.iterates, result.iterates)
