"""The ``all_t`` feature set (Student-t length and indentation): numba kernel == numpy
reference, sampler == exact enumeration, and the density itself against scipy."""

from __future__ import annotations

import numpy as np
import pytest
from scipy import stats
from scipy.special import logsumexp

from romap.inference import gibbs
from romap.inference.exact import enumerate_features
from romap.inference.kernel import KernelSweeper
from romap.inference.reference import reference_sweeps
from romap.model import RomapModel, build_instances
from romap.model.submodels import Gaussian, StudentT, location_scale_from_dict
from tests.model.factories import fitted_model, synthetic_map


def test_student_t_logpdf_matches_scipy() -> None:
    d = StudentT(0.3, 0.2, 4.0)
    x = np.linspace(-3.0, 5.0, 41)
    np.testing.assert_allclose(d.logpdf(x), stats.t.logpdf(x, 4.0, loc=0.3, scale=0.2),
                               rtol=1e-12, atol=1e-12)
    fit = StudentT.fit(x, min_std=0.01)
    assert (fit.mean, fit.std, fit.nu) == pytest.approx((x.mean(), x.std(), 4.0))
    assert StudentT.from_dict(d.to_dict()) == d


def test_family_of_a_file_must_match_the_template() -> None:
    with pytest.raises(ValueError, match="Student-t"):
        location_scale_from_dict(4.0, Gaussian(0.0, 1.0).to_dict())
    with pytest.raises(ValueError, match="Gaussian"):
        location_scale_from_dict(None, StudentT(0.0, 1.0, 4.0).to_dict())
    with pytest.raises(ValueError, match="nu"):
        StudentT.from_dict({"mean": 0.0, "std": 1.0, "nu": -1.0})


def test_all_t_round_trips_its_parameters() -> None:
    model = fitted_model("all_t", seed=3)
    names = [t.name for t in model.templates]
    assert "length_t" in names and "door_indentation_t" in names
    again = RomapModel.from_feature_set("all_t")
    for t, u in zip(model.templates, again.templates, strict=True):
        if t.needs_fit:
            u.set_params(t.get_params())
            assert u.get_params() == t.get_params()
    assert isinstance(model.templates[names.index("door_indentation_t")].model, StudentT)


@pytest.mark.parametrize("seed", [0, 1])
def test_kernel_equals_reference(seed: int) -> None:
    rng = np.random.default_rng(seed)
    model = fitted_model("all_t", seed=seed, scale=1.0)
    inst = build_instances(synthetic_map(rng, 30))[0]
    labels = rng.integers(0, 3, inst.n)
    uniforms = rng.random((6, inst.n))
    ref_labels, ker_labels = labels.copy(), labels.copy()
    trace_ref, feats_ref = reference_sweeps(model, inst, ref_labels, uniforms)
    trace_ker, feats_ker = KernelSweeper(model, inst)(ker_labels, uniforms)
    np.testing.assert_array_equal(trace_ref, trace_ker)
    # relative: the sums hold terms up to ~1e6 (random labels put Walls metres off their line)
    np.testing.assert_allclose(feats_ker, feats_ref, rtol=1e-9, atol=1e-9)
    assert len({tuple(t) for t in trace_ref}) > 1


def test_sampler_marginals_match_enumeration() -> None:
    rng = np.random.default_rng(2)
    model = fitted_model("all_t", seed=2, scale=0.5)
    seg_map = synthetic_map(rng, 6)
    (inst,) = build_instances(seg_map)
    labellings, feats = enumerate_features(model, inst)
    logp = feats @ model.weights
    p = np.exp(logp - logsumexp(logp))
    exact = np.stack([p @ (labellings == lab) for lab in range(3)], axis=1)
    result = gibbs(model, seg_map, n_chains=4, n_sweeps=12500, burn_in=500, seed=2,
                   backend="numba")
    assert np.abs(result.marginals[inst.index] - exact).max() < 0.03
