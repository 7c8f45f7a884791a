"""Tempering, annealing, block moves, starts and decisions against exact enumeration.

Every option must leave the sampled distribution exactly ``p(y | x)``: marginals of 4 chains
are compared with :func:`exact_marginals` on maps of at most 6 segments. Tolerance 0.05: the
Monte Carlo standard error of these runs is below 0.012 (at least 2,000 effective draws of a
0/1 indicator), so 0.05 is over 4 standard errors.
"""

from __future__ import annotations

import itertools
import warnings

import numpy as np
import pytest

from romap.errors import RomapError
from romap.inference import gibbs
from romap.inference.block_moves import BlockMover, wall_run_groups
from romap.inference.convergence import SamplerConvergenceWarning
from romap.inference.exact import exact_marginals
from romap.inference.starts import local_start
from romap.inference.tempering import anneal_schedule, beta_ladder, scaled_model
from romap.labeler import Labeler
from romap.model import LabelView, build_instances
from romap.segment_map import SegmentMap
from tests.model.factories import fitted_model, synthetic_map

TOL = 0.05


def wall_runs_map() -> SegmentMap:
    """Two exact duplicates and a collinear piece on the left, two pieces on the right: the
    duplicates must flip together, which single-site Gibbs cannot do under strong weights."""
    starts = [[0, 1], [0, 1], [2.5, 1.05], [0, -1], [1.2, -1.0], [3.0, -1.0]]
    ends = [[2, 1], [2, 1], [4.0, 1.05], [1.0, -1], [2.9, -1.0], [3.6, -1.2]]
    return SegmentMap.from_arrays(starts, ends, sides=[1, 1, 1, -1, -1, -1])


def max_error(model, seg_map: SegmentMap, **options) -> float:
    r = gibbs(model, seg_map, n_chains=4, n_sweeps=4000, burn_in=200, seed=0, **options)
    (inst,) = build_instances(seg_map)
    exact, _ = exact_marginals(model, inst)
    return float(np.abs(r.marginals - exact).max())


@pytest.fixture(scope="module")
def model():
    return fitted_model("all", seed=0, scale=0.5)


def test_scaled_weights_sample_the_tempered_distribution(model) -> None:
    seg_map = synthetic_map(np.random.default_rng(3), 5)
    hot = scaled_model(model, 0.4)
    np.testing.assert_allclose(hot.weights, 0.4 * model.weights)
    assert max_error(hot, seg_map) < TOL


@pytest.mark.parametrize("options", [{"n_temps": 3, "min_beta": 0.3, "swap_every": 5},
                                     {"anneal": 150}, {"block_every": 5},
                                     {"start": "mixed"}])
def test_options_keep_the_exact_marginals(model, options: dict) -> None:
    assert max_error(model, synthetic_map(np.random.default_rng(4), 6), **options) < TOL


def test_block_moves_keep_exact_marginals_on_wall_runs(model) -> None:
    seg_map = wall_runs_map()
    (inst,) = build_instances(seg_map)
    assert [g.tolist() for g in wall_run_groups(inst)] == [[0, 1, 2], [3, 4]]
    strong = scaled_model(model, 2.0)
    with_blocks = max_error(strong, seg_map, block_every=2)
    assert with_blocks < TOL
    mover = BlockMover(strong, inst)
    assert mover.sides and mover.active


def test_block_move_energy_bookkeeping(model) -> None:
    """After a pass the returned energy is that of the labels left behind."""
    seg_map = wall_runs_map()
    (inst,) = build_instances(seg_map)
    mover = BlockMover(model, inst)
    rng = np.random.default_rng(1)
    labels = np.zeros(inst.n, dtype=np.int64)
    energy = mover.energy(labels)
    for _ in range(20):
        energy = mover.sweep(labels, energy, rng)
        assert energy == pytest.approx(model.energy(LabelView.create(inst, labels)), abs=1e-9)
    assert mover.tried > 0


def test_local_start_is_the_local_model_argmax() -> None:
    """With only local templates the model *is* the local classifier: its start is the
    argmax of the exact marginals."""
    lengths = fitted_model("lengths", seed=2)
    seg_map = synthetic_map(np.random.default_rng(5), 6)
    (inst,) = build_instances(seg_map)
    exact, _ = exact_marginals(lengths, inst)
    np.testing.assert_array_equal(local_start(lengths, inst), np.argmax(exact, axis=1))


def test_best_decision_is_the_highest_energy_kept_state(model) -> None:
    seg_map = synthetic_map(np.random.default_rng(6), 8)
    r = gibbs(model, seg_map, n_chains=3, n_sweeps=60, burn_in=10, seed=2, decision="best")
    np.testing.assert_array_equal(r.labels, r.best_labels)
    (inst,) = build_instances(seg_map)
    best = model.energy(LabelView.create(inst, r.best_labels.astype(np.int64)))
    assert best == pytest.approx(r.energy[:, 10:].max(), abs=1e-9)


def test_plain_settings_are_the_old_sampler(model) -> None:
    seg_map = synthetic_map(np.random.default_rng(7), 10)
    a = gibbs(model, seg_map, n_chains=2, n_sweeps=30, burn_in=5, seed=3)
    b = gibbs(model, seg_map, n_chains=2, n_sweeps=30, burn_in=5, seed=3, n_temps=1, anneal=0,
              block_every=0, start="random")
    np.testing.assert_array_equal(a.counts, b.counts)
    assert a.swap_rate.shape == (0,)


def test_schedules_and_ladders() -> None:
    assert anneal_schedule(0) == []
    stages = anneal_schedule(12)
    assert sum(s for _, s in stages) == 12 and stages[-1][0] < 1.0
    assert all(b1 < b2 for (b1, _), (b2, _) in itertools.pairwise(stages))
    np.testing.assert_allclose(beta_ladder(3, 0.25), [1.0, 0.5, 0.25])
    with pytest.raises(RomapError, match="min_beta"):
        beta_ladder(2, 0.0)


@pytest.mark.parametrize("options", [{"anneal": 300}, {"n_temps": 0}, {"decision": "mode"},
                                     {"start": "classifier"}, {"block_every": -1}])
def test_bad_options_are_refused(model, options: dict) -> None:
    with pytest.raises(RomapError):
        gibbs(model, synthetic_map(np.random.default_rng(0), 3), n_sweeps=400, burn_in=200,
              **options)


def test_labeler_warns_when_chains_disagree(model) -> None:
    frozen = scaled_model(model, 8.0)
    labeler = Labeler.from_model(frozen, n_chains=4, n_sweeps=40, burn_in=10, seed=0)
    with pytest.warns(SamplerConvergenceWarning, match="R-hat"):
        labeler.predict(synthetic_map(np.random.default_rng(9), 30))
    mixing = Labeler.from_model(fitted_model("lengths"), n_chains=4, n_sweeps=400, burn_in=50)
    with warnings.catch_warnings():
        warnings.simplefilter("error", SamplerConvergenceWarning)
        mixing.predict(synthetic_map(np.random.default_rng(9), 5))


def room_map(wall_groups: list[int]) -> SegmentMap:
    """A small room: three wall lines (groups 0, 1, 2; -1 none) as a region's view hands them."""
    starts = [[0, 0], [2.1, 0.02], [4, 0], [4, 2.5], [0, 3], [2.0, 3.0]]
    ends = [[2, 0], [3.9, 0.0], [4, 2.4], [4, 3.0], [1.8, 3.0], [2.9, 3.0]]
    seg_map = SegmentMap.from_arrays(starts, ends, sides=[-1] * 6)
    seg_map.hallways[:] = 0
    seg_map.wall_groups = np.asarray(wall_groups)
    return seg_map


@pytest.mark.parametrize("groups", [[0, 0, 1, 1, 2, 2], [0, 0, 0, 0, 0, -1]])
def test_block_moves_on_wall_groups_other_than_two_sides(model, groups: list[int]) -> None:
    """Rooms have any number of Wall-object groups (and a unit may have one): the moves run
    over every group, find runs along each group's own wall, and keep the exact marginals."""
    seg_map = room_map(groups)
    (inst,) = build_instances(seg_map)
    mover = BlockMover(model, inst)
    assert len(mover.sides) == inst.n_groups == len(set(groups) - {-1})
    if groups[0] == groups[1] == 0 and groups[4] == 2:
        assert [0, 1] in [g.tolist() for g in wall_run_groups(inst)]
    assert max_error(model, seg_map, block_every=2) < TOL


def test_swap_moves_alone_keep_the_exact_marginals(model, monkeypatch: pytest.MonkeyPatch
                                                   ) -> None:
    """The Wall/Other swap is a valid Metropolis move on its own (the others switched off).
    Weak weights, so that Gibbs mixes and often-accepted swaps would show any bias."""
    monkeypatch.setattr(BlockMover, "side_move", lambda self, labels, m, e, rng: e)
    monkeypatch.setattr(BlockMover, "run_move", lambda self, labels, g, e, rng: e)
    monkeypatch.setattr("romap.inference.block_moves.cluster_move",
                        lambda inst, energy_of, labels, e, rng: (e, False))
    weak = scaled_model(model, 0.3)
    seg_map = wall_runs_map()
    (inst,) = build_instances(seg_map)
    mover = BlockMover(weak, inst)
    labels = np.array([0, 2, 2, 0, 2, 1], dtype=np.int64)
    energy = mover.energy(labels)
    rng = np.random.default_rng(0)
    for _ in range(30):
        energy = mover.sweep(labels, energy, rng)
        assert np.sum(labels == 0) == 2 and np.sum(labels == 1) == 1  # counts kept
    assert mover.accepted > 10
    assert max_error(weak, seg_map, block_every=1) < TOL
