"""Door rows against an independent per-group loop; fitted spreads; defined when a row is empty."""

from __future__ import annotations

import math

import numpy as np
import pytest

from romap.model import LabelView, build_instances
from romap.model.templates_rows import DoorRows
from tests.model.factories import fitted_model, synthetic_map


def _brute(t: DoorRows, inst, labels) -> np.ndarray:
    """Per group: Doors' indentation to the TLS line (eigenvector of the scatter) and log-length,
    spread around the group's mean, by explicit loops."""
    out = np.zeros(2)
    for g in range(inst.n_groups):
        members = [i for i in range(inst.n) if inst.group[i] == g]
        walls = [i for i in members if labels[i] == 0]
        doors = [i for i in members if labels[i] == 1]
        widths = [math.log(inst.lengths[i]) for i in doors]
        inds = []
        if walls:
            t01 = (np.arange(4000) + 0.5) / 4000
            pts = np.concatenate([inst.a[i] + t01[:, None] * (inst.b[i] - inst.a[i])
                                  for i in walls])
            wts = np.concatenate([np.full(len(t01), inst.lengths[i]) for i in walls])
            c = (wts[:, None] * pts).sum(0) / wts.sum()
            cov = (wts[:, None, None] * np.einsum("ni,nj->nij", pts - c, pts - c)).sum(0)
            n = np.linalg.eigh(cov)[1][:, 0]
            inds = [min(abs((inst.a[i] - c) @ n), abs((inst.b[i] - c) @ n)) for i in doors]
        for j, (x, std) in enumerate(((inds, t.indentation_std), (widths, t.width_std))):
            if x:
                out[j] -= sum((v - np.mean(x)) ** 2 for v in x) / (2 * std**2)
    return out


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_features_match_brute_force(seed: int) -> None:
    rng = np.random.default_rng(seed)
    model = fitted_model("rows", seed=seed)
    t = model.template("door_rows")
    inst = build_instances(synthetic_map(rng, 14))[0]
    for labels in (rng.integers(0, 3, inst.n), np.where(rng.random(inst.n) < 0.6, 0, 1)):
        got = t.full(LabelView.create(inst, labels))
        np.testing.assert_allclose(got, _brute(t, inst, labels), rtol=1e-4, atol=1e-6)


def test_fitted_spreads_are_within_row() -> None:
    model = fitted_model("rows", seed=0)
    t = model.template("door_rows")
    # the factory's doors: length N(0.9, 0.05) -> log-length std ~0.056; depth U(0.05, 0.2)
    assert 0.03 < t.width_std < 0.09
    assert 0.02 < t.indentation_std < 0.08
    again = DoorRows()
    again.set_params(t.get_params())
    assert again.get_params() == t.get_params()


def test_rows_without_doors_or_walls_are_zero() -> None:
    model = fitted_model("rows", seed=0)
    t = model.template("door_rows")
    inst = build_instances(synthetic_map(np.random.default_rng(5), 10))[0]
    assert np.all(t.full(LabelView.create(inst, np.zeros(inst.n, dtype=int))) == 0.0)
    doors_only = t.full(LabelView.create(inst, np.ones(inst.n, dtype=int)))
    assert doors_only[0] == 0.0  # no Wall line: no indentations
    assert doors_only[1] < 0.0  # widths still spread
    assert np.all(np.isfinite(doors_only))


@pytest.mark.parametrize("bad", [0.0, -1.0, float("inf"), float("nan")])
def test_bad_spreads_are_refused(bad: float) -> None:
    with pytest.raises(ValueError, match="door_rows width_std must be a finite positive"):
        DoorRows().set_params({"indentation_std": 0.05, "width_std": bad})
