"""One Gibbs chain of one hallway: replicas at their temperatures, random streams, swaps."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from romap.inference.block_moves import BlockMover
from romap.inference.result import SampleAccumulator
from romap.inference.tempering import SweeperCache, anneal_schedule, swap_replicas
from romap.labels import N_LABELS
from romap.model.instance import HallwayInstance
from romap.model.model import RomapModel

#: Uniforms drawn at once (per chain) are about this many numbers (bounds memory).
BLOCK_NUMBERS = 1 << 20

SweepFn = Callable[[np.ndarray, np.ndarray], tuple[np.ndarray, np.ndarray]]


class Chain:
    """One chain of one hallway: its replicas' states, random streams and sweep count."""

    def __init__(self, model: RomapModel, inst: HallwayInstance, sweepers: SweeperCache,
                 *, betas: np.ndarray, seed: int, h: int, c: int,
                 mover: BlockMover | None = None, block_every: int = 0) -> None:
        self.model, self.inst, self.sweepers, self.betas = model, inst, sweepers, betas
        self.mover = mover if mover is not None and mover.active and block_every > 0 else None
        self.block_every = block_every
        self.block_rng = np.random.default_rng(np.random.SeedSequence(seed,
                                                                      spawn_key=(h, c, 0, 1)))
        self.h, self.c, self.done = h, c, 0
        keys = [(h, c)] + [(h, c, r) for r in range(1, len(betas))]
        self.rngs = [np.random.default_rng(np.random.SeedSequence(seed, spawn_key=k))
                     for k in keys]
        self.swap_rng = np.random.default_rng(np.random.SeedSequence(seed, spawn_key=(h, c, 0)))
        self.states = [rng.integers(0, N_LABELS, size=inst.n).astype(np.int64)
                       for rng in self.rngs]
        self.energies = np.zeros(len(betas))
        self.block = max(1, BLOCK_NUMBERS // max(inst.n, 1))

    def set_start(self, labels: np.ndarray) -> None:
        for state in self.states:
            state[:] = labels

    def _sweeps(self, r: int, size: int, beta: float, acc: SampleAccumulator) -> None:
        """``size`` sweeps of replica ``r`` at ``beta`` times its temperature, recorded if r=0."""
        left = size
        while left > 0:
            step = min(self.block, left)
            sweeper = self.sweepers(float(self.betas[r] * beta))
            trace, feats = sweeper(self.states[r], self.rngs[r].random((step, self.inst.n)))
            self.energies[r] = float(feats[-1] @ self.model.weights)
            if r == 0:
                acc.record(self.inst, self.c, self.done + size - left, trace=trace, feats=feats,
                           weights=self.model.weights)
            left -= step

    def advance(self, size: int, beta: float, acc: SampleAccumulator) -> None:
        """``size`` sweeps of every replica at ``beta`` times its temperature, no swaps."""
        for r in range(len(self.betas)):
            self._sweeps(r, size, beta, acc)
        self.done += size

    def block_pass(self) -> None:
        """One block move per group on the β = 1 replica (nothing without a mover)."""
        if self.mover is not None:
            self.energies[0] = self.mover.sweep(self.states[0], float(self.energies[0]),
                                                self.block_rng)

    def first_run(self, anneal: int, n_sweeps: int, swap_every: int,
                  acc: SampleAccumulator) -> None:
        """Annealing stages (a block pass after each), then sweeps up to ``n_sweeps``: the
        start every driver gives a fresh chain."""
        for beta, size in anneal_schedule(anneal):
            self.advance(size, beta, acc)
            self.block_pass()
        self.run(n_sweeps - self.done, swap_every, acc)

    def run(self, size: int, swap_every: int, acc: SampleAccumulator) -> None:
        """The remaining sweeps: a swap pass (several replicas) after every ``swap_every``
        sweeps, a block pass (with a mover) after every ``block_every``."""
        tempering = len(self.betas) > 1
        if not tempering and self.mover is None:
            self.advance(size, 1.0, acc)
            return
        step = swap_every if tempering else self.block_every
        end, since_block = self.done + size, 0
        while self.done < end:
            chunk = min(step, end - self.done)
            self.advance(chunk, 1.0, acc)
            if tempering:
                swap_replicas(self.states, self.energies, self.betas,
                              self.swap_rng.random(len(self.betas) - 1), acc.swaps)
                acc.swap_rounds += 1
            since_block += chunk
            if self.mover is not None and since_block >= self.block_every:
                self.block_pass()
                since_block = 0


