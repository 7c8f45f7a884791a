"""Adding a template is one small class: this one is the example quoted in docs/model.md."""

from __future__ import annotations

import numpy as np
import pytest

from romap.errors import RomapError
from romap.inference import gibbs
from romap.labels import LABEL_CODES, N_LABELS
from romap.model import LabelView, RomapModel, Template, build_instances
from romap.model.template import template_by_name
from tests.model.factories import synthetic_map


class CrossAxis(Template):
    """Per label: sum of |cos| of the angle between a segment and the hallway normal
    (1 for segments across the hallway, 0 along it). An indicator-like local feature."""

    name = "cross_axis"

    def feature_names(self) -> list[str]:
        return [f"cross_axis:{c}" for c in LABEL_CODES]

    def full(self, view: LabelView) -> np.ndarray:
        across = np.abs(view.inst.dirs @ view.inst.outward[0])
        return np.bincount(view.labels, weights=across, minlength=N_LABELS)

    def local(self, view: LabelView, k: int) -> np.ndarray:
        out = np.zeros(N_LABELS)
        out[view.labels[k]] = abs(view.inst.dirs[k] @ view.inst.outward[0])
        return out


def _model() -> RomapModel:
    rng = np.random.default_rng(0)
    base = RomapModel.from_feature_set("lengths+neighbors")
    model = RomapModel([*base.templates, CrossAxis()])
    model.fit_submodels([synthetic_map(rng, 30)])
    model.weights = model.initial_weights() + rng.normal(0, 1, model.n_features)
    return model


def test_custom_template_conditionals_match_full() -> None:
    model = _model()
    assert model.feature_names[-3:] == ["cross_axis:W", "cross_axis:D", "cross_axis:O"]
    inst = build_instances(synthetic_map(np.random.default_rng(1), 12))[0]
    view = LabelView.create(inst, np.random.default_rng(2).integers(0, 3, inst.n))
    for k in range(inst.n):
        cond = model.conditional_features(view, k)
        for lab in range(3):
            np.testing.assert_allclose(cond[lab], model.features(view.changed(k, lab)),
                                       atol=1e-12)


def test_custom_template_samples_on_numpy_backend_only() -> None:
    model = _model()
    seg_map = synthetic_map(np.random.default_rng(3), 8)
    result = gibbs(model, seg_map, n_chains=1, n_sweeps=20, burn_in=5, seed=1)  # auto->numpy
    assert result.marginals.shape == (8, 3)
    np.testing.assert_allclose(result.marginals.sum(axis=1), 1.0)
    with pytest.raises(RomapError, match="no numba kernel"):
        gibbs(model, seg_map, n_sweeps=2, burn_in=0, backend="numba")


def test_unregistered_template_cannot_be_loaded_by_name() -> None:
    with pytest.raises(RomapError, match="unknown template 'cross_axis'"):
        template_by_name("cross_axis")
