"""Gibbs sampling of a map's labels: chains, tempering, burn-in, kept samples, convergence.

Each hallway (and the group of loose segments) is an independent Markov network, sampled on its
own by ``n_chains`` chains. A chain starts from uniformly random labels, the model's local
classifier (:mod:`.starts`) or a given ``init``, and runs ``n_sweeps`` systematic-scan sweeps
(every segment once per sweep, in index order); the states after sweeps ``burn_in .. n_sweeps-1``
are kept. Optional, in the driver only (:mod:`.tempering`; the kernel just gets scaled weights):
the first ``anneal`` sweeps of the burn-in at rising inverse temperature, and parallel tempering
with ``n_temps`` replicas per chain exchanging states every ``swap_every`` sweeps.

**Final labels.** ``decision="counts"`` (default, as in the paper): the label counted most often
over the kept states of all chains, ties going to the lower label (W < D < O), i.e. the mode of
each segment's marginal. ``decision="best"``: the kept state of highest ``w · f`` over all
chains (per hallway), a joint MAP estimate; marginals are the counts either way.

**Convergence.** The split R-hat of every segment's label indicators over the chains
(:mod:`.convergence`) is returned in ``GibbsResult.rhat``; ``converged`` is False when any
exceeds :data:`~romap.inference.convergence.RHAT_THRESHOLD`.

Random numbers come from ``np.random.SeedSequence(seed, spawn_key=(hallway_position, chain))``
for the ``β = 1`` replica (initial labels, then uniforms row by row), ``(.., chain, r)`` for
replica ``r >= 1`` and ``(.., chain, 0)`` for the swap decisions, so results depend only on the
seed, not on the backend or block sizes; without tempering and annealing they are those of the
plain sampler.
"""

from __future__ import annotations

import numpy as np

from romap.errors import RomapError
from romap.inference.block_moves import BlockMover
from romap.inference.chains import Chain, SweepFn
from romap.inference.result import GibbsResult, SampleAccumulator
from romap.inference.starts import check_start, local_start, uses_local
from romap.inference.tempering import SweeperCache, beta_ladder
from romap.labels import N_LABELS
from romap.model.instance import HallwayInstance, build_instances
from romap.model.model import RomapModel
from romap.segment_map import SegmentMap

#: How final labels are chosen (see the module docstring).
DECISIONS = ("counts", "best")

def _check(n_chains: int, n_sweeps: int, burn_in: int, *, anneal: int, n_temps: int,
           swap_every: int, block_every: int, decision: str, start: str) -> None:
    if n_chains < 1 or n_sweeps < 1 or not 0 <= burn_in < n_sweeps:
        msg = (f"need n_chains >= 1 and 0 <= burn_in < n_sweeps, got n_chains={n_chains}, "
               f"n_sweeps={n_sweeps}, burn_in={burn_in}")
        raise RomapError(msg)
    if not 0 <= anneal <= burn_in:
        msg = f"anneal must be in 0..burn_in ({burn_in}) sweeps, got {anneal}"
        raise RomapError(msg)
    if n_temps < 1 or swap_every < 1 or block_every < 0:
        msg = (f"need n_temps >= 1, swap_every >= 1 and block_every >= 0, got {n_temps}, "
               f"{swap_every} and {block_every}")
        raise RomapError(msg)
    if decision not in DECISIONS:
        msg = f"unknown decision {decision!r}, expected one of {', '.join(DECISIONS)}"
        raise RomapError(msg)
    check_start(start)


def resolve_backend(model: RomapModel, backend: str) -> str:
    """``auto`` -> ``numba`` when every template has a kernel, else ``numpy``."""
    if backend == "auto":
        return "numba" if model.kernel_supported else "numpy"
    if backend not in ("numba", "numpy"):
        msg = f"unknown backend {backend!r}, expected auto, numba or numpy"
        raise RomapError(msg)
    if backend == "numba" and not model.kernel_supported:
        custom = [t.name for t in model.templates if t.kernel_slot is None]
        msg = f"templates {custom} have no numba kernel; use backend='numpy'"
        raise RomapError(msg)
    return backend


def make_sweeper(model: RomapModel, inst: HallwayInstance, backend: str) -> SweepFn:
    """A function ``(labels, uniforms) -> (trace, features)`` running sweeps on one hallway."""
    if backend == "numba":
        from romap.inference.kernel import KernelSweeper  # noqa: PLC0415  (lazy: compile)

        return KernelSweeper(model, inst)
    from romap.inference.reference import reference_sweeps  # noqa: PLC0415

    return lambda labels, uniforms: reference_sweeps(model, inst, labels, uniforms)


def gibbs(model: RomapModel, seg_map: SegmentMap, *, n_chains: int = 4, n_sweeps: int = 1000,
          burn_in: int = 200, seed: int = 0, backend: str = "auto",
          keep_samples: bool = False, init: np.ndarray | None = None, start: str = "random",
          anneal: int = 0, n_temps: int = 1, min_beta: float = 0.3, swap_every: int = 10,
          block_every: int = 0, decision: str = "counts",
          block_moves: str = "all") -> GibbsResult:
    """Sample labels of ``seg_map`` under ``model`` (see the module docstring).

    Args:
        model: fitted templates and weights.
        seg_map: the map; its labels are ignored.
        n_chains: independent chains (default 4).
        n_sweeps: sweeps per chain including burn-in (default 1000, as in the paper).
        burn_in: sweeps discarded at the start of each chain (default 200).
        seed: random seed.
        backend: ``auto`` (numba when possible), ``numba`` or ``numpy``.
        keep_samples: also return the feature vector of every kept sample.
        init: optional (N,) initial labels for every chain and replica (e.g. the true labels
            when estimating the likelihood gradient); overrides ``start``. Random initial labels
            are still drawn so the uniforms are the same with or without it.
        start: ``random``, ``local`` (the model's local classifier) or ``mixed`` (alternating).
        anneal: sweeps at the start of the burn-in run at rising inverse temperature (0: none).
        n_temps: replicas per chain for parallel tempering (1: none).
        min_beta: inverse temperature of the hottest replica.
        swap_every: sweeps between replica-exchange proposals.
        block_every: sweeps between passes of block moves (:mod:`.block_moves`) on the β = 1
            replica, also run after every annealing stage (0: none).
        decision: ``counts`` (marginal mode) or ``best`` (highest-energy kept state).
        block_moves: ``all`` (every block move) or ``cluster`` (cluster moves only).
    """
    _check(n_chains, n_sweeps, burn_in, anneal=anneal, n_temps=n_temps, swap_every=swap_every,
           block_every=block_every, decision=decision, start=start)
    backend = resolve_backend(model, backend)
    for t in model.templates:
        t.check_fitted()
    n, n_kept = len(seg_map), n_sweeps - burn_in
    if init is not None:
        init = np.asarray(init)
        if init.shape != (n,) or not np.all((init >= 0) & (init < N_LABELS)):
            msg = f"init must hold {n} labels in 0..2, got shape {init.shape}"
            raise RomapError(msg)
    acc = SampleAccumulator(n, n_chains, n_sweeps, burn_in, n_features=model.n_features,
                            n_temps=n_temps)
    betas = beta_ladder(n_temps, min_beta)
    for h, inst in enumerate(build_instances(seg_map)):
        sweepers = SweeperCache(model, lambda m, i=inst: make_sweeper(m, i, backend))
        mover = BlockMover(model, inst, block_moves) if block_every > 0 else None
        local = None
        for c in range(n_chains):
            chain = Chain(model, inst, sweepers, betas=betas, seed=seed, h=h, c=c, mover=mover,
                          block_every=block_every)
            if init is not None:
                chain.set_start(init[inst.index])
            elif uses_local(start, c):
                local = local_start(model, inst) if local is None else local
                chain.set_start(local)
            chain.first_run(anneal, n_sweeps, swap_every, acc)
            acc.final[c, inst.index] = chain.states[0]
        acc.close_hallway(inst)
    return acc.result(decision, keep_samples, n_kept)


__all__ = ["DECISIONS", "GibbsResult", "gibbs", "make_sweeper", "resolve_backend"]
