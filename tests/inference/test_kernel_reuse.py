"""The kernel's memoised side terms and label CDFs: long chains that mostly keep their labels
(so most steps reuse kept values and many sweeps change nothing) still draw the reference's
samples, and reuse gives bit for bit what recomputing every step gives."""

from __future__ import annotations

import numpy as np
import pytest

from romap.inference.kernel import KernelSweeper
from romap.model import build_instances
from tests.inference.sweeps import assert_kernel_matches_reference
from tests.model.factories import fitted_model, synthetic_map


def _confident(seed: int, features: str = "all", coupling: float = 3.0):
    model = fitted_model(features, seed=seed, scale=1.0)
    model.weights = coupling * model.weights  # a cold chain: labels rarely change
    return model


@pytest.mark.parametrize(("seed", "coupling"), [(0, 1.0), (1, 3.0)])
def test_reused_rows_give_the_reference_samples(seed: int, coupling: float) -> None:
    rng = np.random.default_rng(seed)
    model = _confident(seed, coupling=coupling)
    trace_ref = assert_kernel_matches_reference(model, rng, 30, 40)
    changes = (trace_ref[1:] != trace_ref[:-1]).sum(axis=1)
    # both paths exercised: sweeps that change labels (resync) and sweeps that change none
    assert (changes > 0).sum() >= 3
    assert (changes == 0).sum() >= 3


@pytest.mark.parametrize("features", ["lengths+neighbors", "all"])
@pytest.mark.parametrize("coupling", [0.3, 3.0])
def test_reuse_equals_recomputation_bit_for_bit(features: str, coupling: float) -> None:
    rng = np.random.default_rng(5)
    model = _confident(2, features, coupling)
    inst = build_instances(synthetic_map(rng, 60))[0]
    labels = rng.integers(0, 3, inst.n)
    uniforms = rng.random((300, inst.n))
    lab_on, lab_off = labels.copy(), labels.copy()
    trace_on, feats_on = KernelSweeper(model, inst, reuse=True)(lab_on, uniforms)
    trace_off, feats_off = KernelSweeper(model, inst, reuse=False)(lab_off, uniforms)
    np.testing.assert_array_equal(trace_on, trace_off)
    np.testing.assert_array_equal(lab_on, lab_off)
    np.testing.assert_array_equal(feats_on, feats_off)
    assert len({tuple(t) for t in trace_on}) > 1
