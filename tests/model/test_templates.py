"""Every built-in template against an independent per-clique loop, and the locality contract."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.stats import norm

from romap.errors import RomapError
from romap.model import FEATURE_SETS, LabelView, RomapModel, build_instances
from tests.model.factories import fitted_model, synthetic_map
from tests.model.tolerances import (
    assert_features_close,
    line_tolerance,
    rounding_tolerance,
)


def _line(inst, labels, s):
    """TLS line of side s by eigen-decomposition of the exact scatter (independent code)."""
    walls = [i for i in range(inst.n) if inst.group[i] == s and labels[i] == 0]
    if not walls:
        return None
    t = (np.arange(2000) + 0.5) / 2000
    pts, wts = [], []
    for i in walls:
        pts.append(inst.a[i] + t[:, None] * (inst.b[i] - inst.a[i]))
        wts.append(np.full(len(t), inst.lengths[i] / len(t)))
    pts, wts = np.concatenate(pts), np.concatenate(wts)
    c = (wts[:, None] * pts).sum(0) / wts.sum()
    cov = (wts[:, None, None] * np.einsum("ni,nj->nij", pts - c, pts - c)).sum(0)
    n = np.linalg.eigh(cov)[1][:, 0]
    if n @ inst.outward[s] < 0:
        n = -n
    return n, float(n @ c)


def _brute(model: RomapModel, inst, labels) -> dict[str, float]:
    """Features by explicit loops over cliques, from the fitted sub-model parameters."""
    f: dict[str, float] = dict.fromkeys(model.feature_names, 0.0)
    lines = {s: _line(inst, labels, s) for s in range(inst.n_groups)}
    length = model.template("length").models
    align = model.template("wall_alignment").std
    ind_model = model.template("door_indentation").model
    rel = model.template("wall_relation")
    var_std = model.template("indentation_variance").std
    codes = "WDO"
    inds = []
    for i in range(inst.n):
        y = int(labels[i])
        f[f"bias:{codes[y]}"] += 1
        f[f"length:{codes[y]}"] += norm.logpdf(np.log(inst.lengths[i]), length[y].mean,
                                               length[y].std)
        s = int(inst.group[i])
        line = lines.get(s) if s >= 0 else None
        if line is None:
            if y > 0:
                f[f"no_wall:{codes[y]}"] += 1
            continue
        n, c = line
        da, db = inst.a[i] @ n - c, inst.b[i] @ n - c
        if y == 0:
            tt = (np.arange(20000) + 0.5) / 20000
            msd = np.mean((da + tt * (db - da)) ** 2)
            f["alignment"] += norm.logpdf(math.sqrt(msd), 0, align)
            continue
        j = y - 1
        mid = 0.5 * (da + db)
        ang = math.acos(min(1.0, abs(inst.dirs[i] @ np.array([n[1], -n[0]]))))
        f[f"distance:{codes[y]}"] += rel.distance[j].logpdf(np.array([mid]))[0]
        f[f"angle:{codes[y]}"] += rel.angle[j].logpdf(np.array([ang]))[0]
        if y == 1:
            ind = min(abs(da), abs(db))
            inds.append(ind)
            f["indentation"] += norm.logpdf(ind, ind_model.mean, ind_model.std)
    for i, j in inst.pairs:
        pair = "".join(sorted(codes[labels[i]] + codes[labels[j]], key="WDO".index))
        f[f"pair:{pair}"] += 1
    if inds:
        f["indentation_variance"] = -0.5 * np.sum((np.array(inds) - np.mean(inds)) ** 2) \
            / var_std**2
    return f


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_full_features_match_brute_force(seed: int) -> None:
    rng = np.random.default_rng(seed)
    model = fitted_model("all", seed=seed)
    inst = build_instances(synthetic_map(rng, 14))[0]
    for labels in (rng.integers(0, 3, inst.n), rng.integers(0, 3, inst.n),
                   np.where(rng.random(inst.n) < 0.8, 0, 1)):
        got = dict(zip(model.feature_names, model.features(LabelView.create(inst, labels)),
                       strict=True))
        want = _brute(model, inst, labels)
        for name in model.feature_names:
            assert got[name] == pytest.approx(want[name], rel=1e-5, abs=1e-5), name


@settings(max_examples=20, deadline=None)
@given(st.integers(0, 2**32 - 1), st.sampled_from(sorted(FEATURE_SETS)))
def test_local_contains_every_dependence_on_yk(seed: int, features: str) -> None:
    rng = np.random.default_rng(seed)
    model = fitted_model(features, seed=seed % 3)
    inst = build_instances(synthetic_map(rng, int(rng.integers(1, 12))))[0]
    view = LabelView.create(inst, rng.integers(0, 3, inst.n))
    for t in model.templates:
        for k in range(inst.n):
            views = [LabelView.create(inst, view.changed(k, lab).labels) for lab in range(3)]
            full = [t.full(v) for v in views]
            loc = [t.local(v, k) for v in views]
            rest = [f - lo for f, lo in zip(full, loc, strict=True)]
            for lab in (1, 2):
                tol = rounding_tolerance(full[0], loc[0], full[lab], loc[lab])
                assert_features_close(rest[lab], rest[0], tol, what=f"{t.name}, k={k}")


@settings(max_examples=20, deadline=None)
@given(st.integers(0, 2**32 - 1), st.sampled_from(["all", "rows", "all_u", "all_ud", "all_udr"]))
def test_incremental_features_equal_full_recomputation(seed: int, features: str) -> None:
    """Random label changes applied with O(1) Wall updates vs recomputation from scratch.

    Tolerances are relative to the magnitude of the summed terms, plus the features' measured
    sensitivity to the difference between updated and recomputed Wall lines (see
    :mod:`tests.model.tolerances`): random labellings put Doors metres from their Wall line
    (terms of ~1e3) and may leave one short Wall far from the origin (an ill-conditioned line).
    """
    rng = np.random.default_rng(seed)
    model = fitted_model(features, seed=seed % 3)
    inst = build_instances(synthetic_map(rng, int(rng.integers(1, 25))))[0]
    view = LabelView.create(inst, rng.integers(0, 3, inst.n))
    feats = model.features(view)
    summed = np.abs(feats)  # magnitude of every term that entered the running vector
    for _ in range(30):
        k, new = int(rng.integers(inst.n)), int(rng.integers(3))
        cond = model.conditional_features(view, k)
        loc_old = model.local(view, k)
        view = view.changed(k, new)
        loc_new = model.local(view, k)
        feats = feats - loc_old + loc_new  # local update of the full vector
        summed = summed + np.abs(loc_old) + np.abs(loc_new) + np.abs(feats)
        full = LabelView.create(inst, view.labels)
        np.testing.assert_allclose(view.walls.stats, full.walls.stats, rtol=0,
                                   atol=float(rounding_tolerance(summed_stats(inst)).max()))
        want = model.features(full)
        lines = line_tolerance(model, view, full)
        assert_features_close(feats, want, rounding_tolerance(summed, want) + lines,
                              what="running features")
        assert_features_close(cond[new], want, rounding_tolerance(cond[new], want, summed)
                              + lines, what="conditional features")
        energy_tol = float(np.abs(model.weights) @ (rounding_tolerance(want, summed) + lines))
        assert abs(model.energy(view) - float(model.weights @ want)) <= energy_tol


def summed_stats(inst) -> np.ndarray:
    """Magnitude of the Wall statistics after many updates: 64 x every segment's moments."""
    return 64.0 * (1.0 + np.abs(inst.moments).sum(axis=0))


def test_feature_sets_and_names() -> None:
    assert RomapModel.from_feature_set("lengths").feature_names == [
        "bias:W", "bias:D", "bias:O", "length:W", "length:D", "length:O"]
    assert RomapModel.from_feature_set("lengths+neighbors").n_features == 12
    assert RomapModel.from_feature_set("all").n_features == 21
    with pytest.raises(RomapError, match="unknown feature set"):
        RomapModel.from_feature_set("colour")


def test_unfitted_template_raises_clear_error() -> None:
    model = RomapModel.from_feature_set("all")
    inst = build_instances(synthetic_map(np.random.default_rng(0), 5))[0]
    with pytest.raises(RomapError, match="not fitted"):
        model.features(LabelView.create(inst, np.zeros(inst.n, dtype=int)))


def test_model_dict_round_trip_gives_same_features() -> None:
    model = fitted_model("all", seed=4)
    again = RomapModel.from_dict(model.to_dict())
    inst = build_instances(synthetic_map(np.random.default_rng(5), 20))[0]
    view = LabelView.create(inst, np.random.default_rng(6).integers(0, 3, inst.n))
    np.testing.assert_array_equal(model.features(view), again.features(view))
    np.testing.assert_array_equal(model.weights, again.weights)


def test_no_wall_state_is_finite() -> None:
    model = fitted_model("all")
    inst = build_instances(synthetic_map(np.random.default_rng(7), 12))[0]
    for value in (1, 2):
        f = model.features(LabelView.create(inst, np.full(inst.n, value)))
        assert np.all(np.isfinite(f))
        assert f[model.feature_names.index(f"no_wall:{'WDO'[value]}")] == inst.n
