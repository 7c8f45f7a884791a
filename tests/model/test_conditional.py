"""Conditional feature vectors equal full recomputation for every segment and label."""

from __future__ import annotations

import numpy as np
import pytest

from romap.model import LabelView, build_instances
from tests.model.factories import fitted_model, synthetic_map


@pytest.mark.parametrize("features", ["lengths", "lengths+neighbors", "all"])
def test_conditional_features_match_full(features: str) -> None:
    rng = np.random.default_rng(3)
    model = fitted_model(features)
    inst = build_instances(synthetic_map(rng, 16))[0]
    view = LabelView.create(inst, rng.integers(0, 3, inst.n))
    for k in range(inst.n):
        cond = model.conditional_features(view, k)
        for lab in range(3):
            full = model.features(LabelView.create(inst, view.changed(k, lab).labels))
            np.testing.assert_allclose(cond[lab], full, rtol=0, atol=1e-9)
