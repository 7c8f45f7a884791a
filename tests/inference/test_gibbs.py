"""Sampler contract: shapes, seeding, backends, energy trace, edge-case maps."""

from __future__ import annotations

import importlib

import numpy as np
import pytest

from romap.errors import RomapError
from romap.inference import gibbs
from romap.inference.exact import exact_marginals
from romap.labels import Label
from romap.model import LabelView, build_instances
from romap.segment_map import LEFT, NO_HALLWAY, SegmentMap
from tests.model.factories import fitted_model, synthetic_map


def test_result_shapes_and_energy_trace() -> None:
    model = fitted_model("all", seed=1)
    seg_map = synthetic_map(np.random.default_rng(1), 20, n_hallways=2)
    r = gibbs(model, seg_map, n_chains=3, n_sweeps=30, burn_in=10, seed=4, keep_samples=True)
    n = len(seg_map)
    assert r.labels.shape == (n,) and r.counts.shape == (n, 3)
    assert r.counts.sum(axis=1).tolist() == [3 * 20] * n
    np.testing.assert_allclose(r.marginals.sum(axis=1), 1.0)
    assert r.energy.shape == (3, 30)
    assert r.sample_features.shape == (60, model.n_features)
    np.testing.assert_allclose(r.mean_features, r.sample_features.mean(axis=0))
    # kept energies are w . f of the kept samples
    np.testing.assert_allclose(r.energy[:, 10:].reshape(-1), r.sample_features @ model.weights)
    assert np.array_equal(r.labels, np.argmax(r.counts, axis=1))
    final = r.final_labels[0]
    f_final = model.map_features(seg_map, final)
    assert float(model.weights @ f_final) == pytest.approx(r.energy[0, -1], abs=1e-9)


def test_seeded_and_backend_independent() -> None:
    model = fitted_model("all", seed=2)
    seg_map = synthetic_map(np.random.default_rng(2), 12)
    a = gibbs(model, seg_map, n_chains=2, n_sweeps=8, burn_in=2, seed=7, backend="numba")
    b = gibbs(model, seg_map, n_chains=2, n_sweeps=8, burn_in=2, seed=7, backend="numpy")
    c = gibbs(model, seg_map, n_chains=2, n_sweeps=8, burn_in=2, seed=8, backend="numba")
    np.testing.assert_array_equal(a.counts, b.counts)
    np.testing.assert_array_equal(a.final_labels, b.final_labels)
    np.testing.assert_allclose(a.energy, b.energy, atol=1e-8)
    assert not np.array_equal(a.final_labels, c.final_labels)


def test_block_boundaries_do_not_change_samples(monkeypatch: pytest.MonkeyPatch) -> None:
    """Uniforms drawn in blocks: results must not depend on the block size... except via the
    random stream, which is consumed identically (row by row)."""
    g = importlib.import_module("romap.inference.chains")

    model = fitted_model("all", seed=3)
    seg_map = synthetic_map(np.random.default_rng(3), 10)
    whole = gibbs(model, seg_map, n_chains=1, n_sweeps=9, burn_in=3, seed=1)
    monkeypatch.setattr(g, "BLOCK_NUMBERS", 20)  # 2 sweeps per block
    blocks = gibbs(model, seg_map, n_chains=1, n_sweeps=9, burn_in=3, seed=1)
    np.testing.assert_array_equal(whole.counts, blocks.counts)
    np.testing.assert_allclose(whole.energy, blocks.energy)


@pytest.mark.parametrize(("n_chains", "n_sweeps", "burn_in"), [(0, 10, 0), (1, 0, 0),
                                                                 (1, 10, 10), (1, 10, -1)])
def test_bad_settings_are_rejected(n_chains: int, n_sweeps: int, burn_in: int) -> None:
    model = fitted_model("lengths")
    with pytest.raises(RomapError, match="burn_in"):
        gibbs(model, synthetic_map(np.random.default_rng(0), 3), n_chains=n_chains,
              n_sweeps=n_sweeps, burn_in=burn_in)


def _check_exact(seg_map: SegmentMap, features: str = "all", tol: float = 0.04,
                 coupling: float = 1.0) -> None:
    model = fitted_model(features, seed=0, scale=0.5)
    model.weights = coupling * model.weights
    r = gibbs(model, seg_map, n_chains=4, n_sweeps=8000, burn_in=200, seed=0)
    for inst in build_instances(seg_map):
        exact, _ = exact_marginals(model, inst)
        assert np.abs(r.marginals[inst.index] - exact).max() < tol
        assert np.all(np.isfinite(r.energy))


def test_one_segment() -> None:
    seg_map = SegmentMap.from_arrays([[0.0, 1.0]], [[1.0, 1.0]], sides=[LEFT])
    _check_exact(seg_map)


def test_hallway_with_only_doors() -> None:
    rng = np.random.default_rng(4)
    seg_map = synthetic_map(rng, 40)
    doors = np.flatnonzero(seg_map.true_labels == Label.DOOR)[:5]
    _check_exact(seg_map.subset(doors))


def test_all_segments_on_one_side() -> None:
    seg_map = synthetic_map(np.random.default_rng(5), 12)
    one = seg_map.subset(np.flatnonzero(seg_map.sides == LEFT)[:5])
    _check_exact(one)


def test_overlapping_and_duplicate_segments() -> None:
    """Exact duplicates: single-site Gibbs is metastable when they must flip together under
    strong weights (an Other lying exactly on a one-segment Wall is very unlikely), so the
    exactness check runs at weaker coupling; features stay finite and equal for duplicates."""
    starts = [[0, 1], [0, 1], [0.5, 1.0], [0, -1], [0.2, -1.0]]
    ends = [[2, 1], [2, 1], [1.5, 1.0], [2, -1], [0.9, -1.0]]
    seg_map = SegmentMap.from_arrays(starts, ends, sides=[1, 1, 1, -1, -1])
    _check_exact(seg_map, coupling=0.3)
    model = fitted_model("all", seed=0)
    (inst,) = build_instances(seg_map)
    for labels in ([0, 0, 0, 0, 0], [0, 2, 1, 0, 2], [2, 2, 1, 1, 0]):
        view = LabelView.create(inst, np.array(labels))
        assert np.all(np.isfinite(model.features(view)))
        for k in range(inst.n):
            assert np.all(np.isfinite(model.conditional_proba(view, k)))
    dup = LabelView.create(inst, np.array([1, 1, 0, 0, 0]))
    np.testing.assert_allclose(model.conditional_proba(dup, 0), model.conditional_proba(dup, 1),
                               atol=1e-12)


def test_segments_without_hallway() -> None:
    seg_map = SegmentMap.from_arrays([[0, 0], [1.1, 0], [3, 0]], [[1, 0], [2, 0.5], [3, 1]],
                                     hallways=[NO_HALLWAY] * 3)
    _check_exact(seg_map)


def test_ten_thousand_segments_run() -> None:
    """Two sweeps over a 10,000-segment hallway: runs, finite, linear-size outputs."""
    model = fitted_model("all", seed=0)
    seg_map = synthetic_map(np.random.default_rng(6), 10000)
    r = gibbs(model, seg_map, n_chains=1, n_sweeps=2, burn_in=1, seed=0)
    assert r.marginals.shape == (10000, 3)
    assert np.all(np.isfinite(r.energy))
    assert set(np.unique(r.labels)) <= {0, 1, 2}


def test_init_labels_start_every_chain() -> None:
    model = fitted_model("all", seed=1)
    seg_map = synthetic_map(np.random.default_rng(8), 10)
    truth = seg_map.true_labels
    r = gibbs(model, seg_map, n_chains=2, n_sweeps=1, burn_in=0, seed=0, init=truth)
    rand = gibbs(model, seg_map, n_chains=2, n_sweeps=1, burn_in=0, seed=0)
    assert r.counts.sum() == rand.counts.sum() == 20
    assert not np.array_equal(r.final_labels, rand.final_labels)  # same uniforms, other start
    with pytest.raises(RomapError, match="init must hold 10 labels"):
        gibbs(model, seg_map, n_sweeps=1, burn_in=0, init=np.full(10, 3))
    # the numpy and numba backends stay identical from the same start
    a = gibbs(model, seg_map, n_chains=1, n_sweeps=3, burn_in=0, seed=5, init=truth,
              backend="numpy")
    b = gibbs(model, seg_map, n_chains=1, n_sweeps=3, burn_in=0, seed=5, init=truth,
              backend="numba")
    np.testing.assert_array_equal(a.final_labels, b.final_labels)
