"""The cluster move: a valid Metropolis move on its own, and the one that frees frozen clusters."""

from __future__ import annotations

import numpy as np
import pytest

from romap.errors import RomapError
from romap.inference import gibbs
from romap.inference.block_moves import BlockMover
from romap.inference.cluster_moves import cluster_move, same_label_component, touches_label
from romap.inference.exact import exact_marginals
from romap.inference.gibbs import make_sweeper
from romap.inference.tempering import scaled_model
from romap.model import build_instances
from romap.segment_map import SegmentMap
from tests.model.factories import fitted_model


def clutter_map() -> SegmentMap:
    """Six 0.8 m pieces in two rows, 5 cm apart (neighbour pairs within each row only)."""
    xs = [0.0, 0.85, 1.7]
    starts = [[x, 1.0] for x in xs] + [[x, -1.0] for x in xs]
    ends = [[x + 0.8, 1.0] for x in xs] + [[x + 0.8, -1.0] for x in xs]
    return SegmentMap.from_arrays(starts, ends, sides=[1, 1, 1, -1, -1, -1])


def only_cluster_moves(monkeypatch: pytest.MonkeyPatch) -> None:
    for name in ("side_move", "run_move", "swap_move"):
        monkeypatch.setattr(BlockMover, name, lambda self, labels, m, e, rng: e)


def test_components_by_hand() -> None:
    (inst,) = build_instances(clutter_map())
    labels = np.zeros(inst.n, dtype=np.int64)
    whole = same_label_component(inst, labels, 0)
    # all one label: the component of 0 is everything reachable from it
    reach, todo = {0}, [0]
    while todo:
        for j in inst.neighbours(todo.pop()).tolist():
            if j not in reach:
                reach.add(j)
                todo.append(j)
    assert whole.tolist() == sorted(reach)
    assert not touches_label(inst, labels, whole, 1)
    labels[whole[-1]] = 1
    assert len(whole) == 3
    assert touches_label(inst, labels, same_label_component(inst, labels, 0), 1)


def cluster_chain_error(model, seg_map: SegmentMap, cycles: int = 20000) -> float:
    """Largest |marginal - exact| of one chain alternating a Gibbs sweep and 10 cluster
    proposals (many proposals per sweep, so that a biased move would show)."""
    (inst,) = build_instances(seg_map)
    mover = BlockMover(model, inst)
    sweep = make_sweeper(model, inst, "numba")
    rng = np.random.default_rng(0)
    labels = np.zeros(inst.n, dtype=np.int64)
    counts = np.zeros((inst.n, 3))
    accepted = 0
    for _ in range(cycles):
        sweep(labels, rng.random((1, inst.n)))
        energy = mover.energy(labels)
        for _ in range(10):
            energy, ok = cluster_move(inst, mover.energy, labels, energy, rng)
            accepted += ok
        counts[np.arange(inst.n), labels] += 1
    assert accepted > cycles  # the move is exercised
    exact, _ = exact_marginals(model, inst)
    return float(np.abs(counts / cycles - exact).max())


def test_cluster_moves_keep_the_exact_marginals() -> None:
    # weak weights (label changes of a row cost 1-3 nats): often accepted, so a bias shows
    # (without the whole-component check the error here is several times larger)
    model = scaled_model(fitted_model("lengths+neighbors", seed=2, scale=0.5), 0.5)
    assert cluster_chain_error(model, clutter_map()) < 0.03


def test_cluster_moves_in_block_passes_keep_the_exact_marginals(
        monkeypatch: pytest.MonkeyPatch) -> None:
    only_cluster_moves(monkeypatch)
    model = scaled_model(fitted_model("all", seed=2, scale=0.5), 0.3)
    seg_map = clutter_map()
    (inst,) = build_instances(seg_map)
    mover = BlockMover(model, inst)
    labels = np.zeros(inst.n, dtype=np.int64)
    energy = mover.energy(labels)
    rng = np.random.default_rng(0)
    for _ in range(100):
        energy = mover.sweep(labels, energy, rng)
        assert energy == pytest.approx(mover.energy(labels), abs=1e-9 * (1 + abs(energy)))
    exact, _ = exact_marginals(model, inst)
    r = gibbs(model, seg_map, n_chains=4, n_sweeps=4000, burn_in=200, seed=0, block_every=1)
    assert np.abs(r.marginals - exact).max() < 0.05  # > 4 Monte Carlo standard errors


def test_cluster_move_only_from_a_whole_component() -> None:
    model = fitted_model("all", seed=3, scale=0.5)
    (inst,) = build_instances(clutter_map())
    mover = BlockMover(model, inst)
    rng = np.random.default_rng(1)
    for _ in range(100):
        labels = rng.integers(0, 3, inst.n).astype(np.int64)
        before = labels.copy()
        _, accepted = cluster_move(inst, mover.energy, labels, mover.energy(labels),
                                   np.random.default_rng(int(rng.integers(1 << 30))))
        changed = np.flatnonzero(labels != before)
        if accepted:
            # the changed set is a whole same-label component before and after
            assert len(set(before[changed])) == 1 and len(set(labels[changed])) == 1
            assert same_label_component(inst, before, int(changed[0])).tolist() == \
                changed.tolist()
            assert same_label_component(inst, labels, int(changed[0])).tolist() == \
                changed.tolist()
        else:
            assert len(changed) == 0


def test_cluster_only_block_passes() -> None:
    model = scaled_model(fitted_model("lengths+neighbors", seed=2, scale=0.5), 0.5)
    seg_map = clutter_map()
    (inst,) = build_instances(seg_map)
    mover = BlockMover(model, inst, "cluster")
    assert mover.sides == [] and mover.groups == [] and mover.active
    assert BlockMover(model, inst).sides  # "all": the side moves too
    with pytest.raises(RomapError, match="unknown block moves"):
        BlockMover(model, inst, "some")
    exact, _ = exact_marginals(model, inst)
    r = gibbs(model, seg_map, n_chains=4, n_sweeps=4000, burn_in=200, seed=0, block_every=1,
              block_moves="cluster")
    assert np.abs(r.marginals - exact).max() < 0.05
