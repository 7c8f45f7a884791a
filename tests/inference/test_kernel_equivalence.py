"""The numba kernel draws exactly the reference sampler's samples from the same uniforms."""

from __future__ import annotations

import numpy as np
import pytest

from romap.inference.kernel import KernelSweeper
from romap.inference.reference import reference_sweeps
from romap.model import build_instances
from tests.model.factories import fitted_model, synthetic_map


@pytest.mark.parametrize("features", ["lengths", "lengths+neighbors", "all"])
@pytest.mark.parametrize("seed", [0, 1])
def test_same_samples_and_features(features: str, seed: int) -> None:
    rng = np.random.default_rng(seed)
    model = fitted_model(features, seed=seed, scale=1.0)
    inst = build_instances(synthetic_map(rng, 30))[0]
    labels = rng.integers(0, 3, inst.n)
    uniforms = rng.random((6, inst.n))
    ref_labels, ker_labels = labels.copy(), labels.copy()
    trace_ref, feats_ref = reference_sweeps(model, inst, ref_labels, uniforms)
    trace_ker, feats_ker = KernelSweeper(model, inst)(ker_labels, uniforms)
    np.testing.assert_array_equal(trace_ref, trace_ker)
    np.testing.assert_array_equal(ref_labels, ker_labels)
    np.testing.assert_allclose(feats_ker, feats_ref, rtol=0, atol=1e-9)
    # the chain moved: not a trivially frozen state
    assert len({tuple(t) for t in trace_ref}) > 1
