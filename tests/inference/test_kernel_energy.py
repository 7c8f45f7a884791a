"""The numba energy of a given labelling against the numpy model and the kernel's own record."""

from __future__ import annotations

import numpy as np
import pytest

from romap.inference.kernel import KernelSweeper
from romap.inference.kernel_energy import KernelEnergy
from romap.model import LabelView, build_instances
from tests.model.factories import fitted_model, synthetic_map


@pytest.mark.parametrize("features", ["all", "rows", "all_t", "all_u", "all_udr",
                                      "lengths+neighbors"])
def test_features_equal_the_numpy_model(features: str) -> None:
    model = fitted_model(features, seed=1, scale=0.7)
    rng = np.random.default_rng(5)
    for n in (1, 6, 25):
        (inst,) = build_instances(synthetic_map(rng, n))
        energy = KernelEnergy(model, inst)
        for _ in range(20):
            labels = rng.integers(0, 3, size=inst.n)
            expected = model.features(LabelView.create(inst, labels))
            got = energy.features(labels)
            scale = np.maximum(np.abs(expected), 1.0)
            assert np.all(np.abs(got - expected) <= 1e-9 * scale)
            assert energy(labels) == pytest.approx(float(model.weights @ expected), rel=1e-9,
                                                   abs=1e-9)


def test_features_equal_the_kernel_record_bit_for_bit() -> None:
    model = fitted_model("all", seed=2, scale=0.7)
    rng = np.random.default_rng(8)
    (inst,) = build_instances(synthetic_map(rng, 30))
    sweeper, energy = KernelSweeper(model, inst), KernelEnergy(model, inst)
    labels = rng.integers(0, 3, size=inst.n).astype(np.int64)
    trace, feats = sweeper(labels, rng.random((7, inst.n)))
    for t in range(len(trace)):
        np.testing.assert_array_equal(energy.features(trace[t]), feats[t])
