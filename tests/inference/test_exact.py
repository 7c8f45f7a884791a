"""Sampler marginals against exact enumeration of all 3^n labellings of tiny hallways."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.special import logsumexp

from romap.inference import exact_marginals, exact_mean_features, gibbs
from romap.inference.exact import enumerate_features
from romap.model import build_instances
from tests.model.factories import fitted_model, synthetic_map

#: Largest allowed |sampled - exact| marginal with 4 chains x 12,000 kept sweeps.
MARGINAL_TOLERANCE = 0.03


@pytest.mark.parametrize(("features", "seed", "scale"), [
    ("lengths", 0, 1.0), ("lengths+neighbors", 1, 1.0), ("all", 2, 0.5), ("all", 3, 1.0),
    ("all", 4, 0.3),
])
def test_sampler_marginals_match_enumeration(features: str, seed: int, scale: float) -> None:
    rng = np.random.default_rng(seed)
    model = fitted_model(features, seed=seed, scale=scale)
    seg_map = synthetic_map(rng, 6)
    (inst,) = build_instances(seg_map)
    labellings, feats = enumerate_features(model, inst)
    logp = feats @ model.weights
    p = np.exp(logp - logsumexp(logp))
    exact = np.stack([p @ (labellings == lab) for lab in range(3)], axis=1)
    result = gibbs(model, seg_map, n_chains=4, n_sweeps=12500, burn_in=500, seed=seed,
                   backend="numba")
    err = np.abs(result.marginals[inst.index] - exact).max()
    assert err < MARGINAL_TOLERANCE, (err, exact.round(3))
    # the expectation of the features (the learning gradient) too, in units of their spread
    mean = p @ feats
    std = np.sqrt(p @ (feats - mean) ** 2)
    assert np.all(np.abs(result.mean_features - mean) <= 0.06 * std + 1e-9)


def test_numpy_reference_matches_enumeration_too() -> None:
    rng = np.random.default_rng(5)
    model = fitted_model("all", seed=5, scale=0.5)
    seg_map = synthetic_map(rng, 4)
    (inst,) = build_instances(seg_map)
    exact, _ = exact_marginals(model, inst)
    result = gibbs(model, seg_map, n_chains=2, n_sweeps=750, burn_in=50, seed=0,
                   backend="numpy")
    assert np.abs(result.marginals - exact).max() < 0.1  # 1400 samples: ~5 standard errors


def test_exact_helpers_agree_with_each_other() -> None:
    model = fitted_model("all", seed=6, scale=0.5)
    (inst,) = build_instances(synthetic_map(np.random.default_rng(6), 4))
    labellings, feats = enumerate_features(model, inst)
    marg, log_z = exact_marginals(model, inst)
    assert log_z == pytest.approx(float(logsumexp(feats @ model.weights)))
    p = np.exp(feats @ model.weights - log_z)
    np.testing.assert_allclose(exact_mean_features(model, inst), p @ feats)
    np.testing.assert_allclose(marg.sum(axis=1), 1.0)
    assert len(labellings) == 3**4


def test_exact_marginals_of_independent_segments_are_softmax() -> None:
    """With length features only and no neighbours, segments are independent."""
    model = fitted_model("lengths", seed=0)
    seg_map = synthetic_map(np.random.default_rng(9), 3)
    (inst,) = build_instances(seg_map)
    exact, log_z = exact_marginals(model, inst)
    from romap.model import LabelView  # noqa: PLC0415

    view = LabelView.create(inst, np.zeros(inst.n, dtype=int))
    for k in range(inst.n):
        np.testing.assert_allclose(exact[k], model.conditional_proba(view, k), atol=1e-12)
    assert np.isfinite(log_z)
