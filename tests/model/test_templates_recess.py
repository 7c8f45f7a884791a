"""The recess-shape template: geometry against a drawn recess and an independent all-pairs loop;
features, conditionals against enumeration, incremental updates, kernel, gradient, save/load."""

from __future__ import annotations

import math

import numpy as np
import pytest

from romap.inference.exact import exact_marginals
from romap.inference.kernel_energy import KernelEnergy
from romap.labeler import Labeler
from romap.labels import Label
from romap.learning.pseudo_likelihood import PseudoLikelihoodData, objective
from romap.model import LabelView, RomapModel, build_instances
from romap.model import recess as rc
from romap.model.instance import NEIGHBOUR_RADIUS
from romap.segment_map import SegmentMap
from tests.inference.sweeps import assert_kernel_matches_reference_on
from tests.model.factories import fitted_model, recessed_map

WALL, DOOR, OTHER = int(Label.WALL), int(Label.DOOR), int(Label.OTHER)


def _drawn() -> SegmentMap:
    """Left side: wall, jamb, a door 0.3 m deep, a step back to the next wall; right side: a
    flush door between two walls (no recess)."""
    rows = [((0, 1), (2, 1), WALL), ((2, 1), (2, 1.3), OTHER), ((2, 1.3), (3.6, 1.3), DOOR),
            ((3.62, 1), (6, 1), WALL), ((0, -1), (2, -1), WALL), ((2.02, -1), (2.9, -1), DOOR),
            ((2.92, -1), (6, -1), WALL)]
    return SegmentMap.from_arrays(np.array([r[0] for r in rows], float),
                                  np.array([r[1] for r in rows], float), hallways=[0] * 7,
                                  sides=[1, 1, 1, 1, 2, 2, 2], true_labels=[r[2] for r in rows])


def test_a_drawn_recess_is_found() -> None:
    (inst,) = build_instances(_drawn())
    np.testing.assert_array_equal(inst.recess.ends, [0, 0, 2, 0, 0, 0, 0])
    np.testing.assert_array_equal(inst.recess.jambs, [[2, 1]])
    # CSR lists: the door sees its jamb as flat (role 0), the jamb its door (role 1)
    for k, partners, roles in ((1, [2], [1]), (2, [1], [0])):
        sl = slice(inst.recess.ptr[k], inst.recess.ptr[k + 1])
        assert inst.recess.partner[sl].tolist() == partners
        assert inst.recess.role[sl].tolist() == roles


def _brute_geometry(inst) -> tuple[np.ndarray, set]:
    """The module docstring's definition by explicit loops over every ordered segment pair."""
    ends, jambs = np.zeros(inst.n), set()
    for k in range(inst.n):
        g = int(inst.group[k])
        if g < 0:
            continue
        nrm = inst.outward[g]
        for ek, e in enumerate((inst.a[k], inst.b[k])):
            hit = False
            for j in range(inst.n):
                if j == k:
                    continue
                pts = (inst.a[j], inst.b[j])
                dist = [math.dist(p, q) for p in (inst.a[k], inst.b[k]) for q in pts]
                best = int(np.argmin(dist))
                if dist[best] > NEIGHBOUR_RADIUS or best // 2 != ek:
                    continue
                near, far = pts[best % 2], pts[1 - best % 2]
                cos = abs(float(inst.dirs[k] @ inst.dirs[j]))
                depth = -float((far - e) @ nrm)
                if (cos <= rc.PERPENDICULAR_COS and inst.lengths[j] <= rc.MAX_JAMB
                        and inst.lengths[j] < inst.lengths[k]
                        and rc.MIN_DEPTH <= depth <= rc.MAX_DEPTH):
                    jambs.add((k, j))
                    hit = True
                step = float((e - near) @ nrm)
                if (cos >= rc.PARALLEL_COS and inst.group[j] == g
                        and rc.MIN_DEPTH <= step <= rc.MAX_DEPTH):
                    hit = True
            ends[k] += hit
    return ends, jambs


@pytest.mark.parametrize("seed", [0, 1, 2, 3])
def test_geometry_matches_an_all_pairs_loop(seed: int) -> None:
    (inst,) = build_instances(recessed_map(np.random.default_rng(seed)))
    ends, jambs = _brute_geometry(inst)
    np.testing.assert_array_equal(inst.recess.ends, ends)
    assert {tuple(p) for p in inst.recess.jambs.tolist()} == jambs
    assert len(jambs) > 0 and np.count_nonzero(ends == 2) > 0


def test_features_count_recess_ends_and_jamb_labels() -> None:
    model = RomapModel.from_feature_set("all_udr").fit_submodels([_drawn()])
    t = model.template("recess")
    (inst,) = build_instances(_drawn())
    f = dict(zip(t.feature_names(), t.full(LabelView.create(inst, _drawn().true_labels)),
                 strict=True))
    assert f["recess:D"] == 2 and f["recess:W"] == 0 and f["jamb:DO"] == 1
    assert sum(v for name, v in f.items() if name.startswith("jamb:")) == 1
    labels = np.full(inst.n, OTHER)
    f = t.full(LabelView.create(inst, labels))
    assert f[2] == 2 and f[3 + 3 * OTHER + OTHER] == 1


def _model(seed: int, scale: float = 0.7) -> RomapModel:
    return fitted_model("all_udr", seed=seed, scale=scale)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_conditionals_match_enumeration(seed: int) -> None:
    rng = np.random.default_rng(seed)
    model = _model(seed)
    m = recessed_map(rng, n_doors=2)
    (inst,) = build_instances(m.subset(np.arange(min(len(m), 9))))
    assert inst.n <= 12 and len(inst.recess.jambs) > 0
    marg, _ = exact_marginals(model, inst)
    assert np.all(np.isfinite(marg))
    view = LabelView.create(inst, rng.integers(0, 3, inst.n))
    for k in range(inst.n):
        scores = [model.energy(LabelView.create(inst, view.changed(k, lab).labels))
                  for lab in range(3)]
        want = np.exp(np.array(scores) - max(scores))
        np.testing.assert_allclose(model.conditional_proba(view, k), want / want.sum(),
                                   rtol=1e-9)


@pytest.mark.parametrize("seed", [0, 1])
def test_incremental_equals_full_recomputation(seed: int) -> None:
    rng = np.random.default_rng(seed)
    t = _model(seed).template("recess")
    (inst,) = build_instances(recessed_map(rng))
    view = LabelView.create(inst, rng.integers(0, 3, inst.n))
    feats = t.full(view)
    for _ in range(60):
        k, new = int(rng.integers(inst.n)), int(rng.integers(3))
        old = t.local(view, k)
        view = view.changed(k, new)
        feats = feats - old + t.local(view, k)
        want = t.full(LabelView.create(inst, view.labels))
        # integer counts: exact
        np.testing.assert_array_equal(feats, want)


@pytest.mark.parametrize(("seed", "scale"), [(0, 0.7), (1, 0.7), (2, 0.3)])
def test_kernel_matches_reference(seed: int, scale: float) -> None:
    rng = np.random.default_rng(seed)
    model = _model(seed, scale)
    model.weights[model.slices["recess"]] = rng.normal(0, 2.0, 12)  # the terms matter
    (inst,) = build_instances(recessed_map(rng))
    trace = assert_kernel_matches_reference_on(model, inst, rng, 8)
    assert len({tuple(t) for t in trace}) > 1
    energy = KernelEnergy(model, inst)
    for labels in trace:
        want = model.features(LabelView.create(inst, labels))
        np.testing.assert_allclose(energy.features(labels), want, rtol=1e-9, atol=1e-9)


def test_gradient_matches_finite_differences() -> None:
    rng = np.random.default_rng(4)
    model = _model(1)
    data = PseudoLikelihoodData.from_maps(model, [recessed_map(rng), recessed_map(rng, 3)])
    w = rng.normal(0, 0.5, model.n_features)
    _, grad = objective(w, data, 1.5)
    h = 1e-6
    sl = model.slices["recess"]
    for j in range(sl.start, sl.stop):
        e = np.zeros_like(w)
        e[j] = h
        numeric = (objective(w + e, data, 1.5)[0] - objective(w - e, data, 1.5)[0]) / (2 * h)
        assert grad[j] == pytest.approx(numeric, rel=1e-5, abs=1e-5), model.feature_names[j]
    # the recess features vary in these maps: their gradient is not identically zero
    assert np.any(np.abs(grad[sl]) > 1e-3)


def test_saved_and_loaded(tmp_path) -> None:
    model = _model(2)
    model.weights = np.abs(model.weights)
    Labeler.from_model(model).save(tmp_path / "m.json")
    loaded = Labeler.load(tmp_path / "m.json")._fitted_model()
    (inst,) = build_instances(recessed_map(np.random.default_rng(3)))
    view = LabelView.create(inst, np.ones(inst.n, dtype=np.int64))
    np.testing.assert_array_equal(loaded.features(view), model.features(view))
