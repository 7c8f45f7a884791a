"""The numba kernel draws exactly the reference sampler's samples from the same uniforms."""

from __future__ import annotations

import numpy as np
import pytest

from tests.inference.sweeps import assert_kernel_matches_reference
from tests.model.factories import fitted_model


@pytest.mark.parametrize("features",
                         ["lengths", "lengths+neighbors", "all", "rows", "all_u", "all_ud",
                          "all_udr"])
@pytest.mark.parametrize("seed", [0, 1])
def test_same_samples_and_features(features: str, seed: int) -> None:
    rng = np.random.default_rng(seed)
    model = fitted_model(features, seed=seed, scale=1.0)
    trace_ref = assert_kernel_matches_reference(model, rng, 30, 6)
    # the chain moved: not a trivially frozen state
    assert len({tuple(t) for t in trace_ref}) > 1
