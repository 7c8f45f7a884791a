"""Sample a unit until its marginals are trustworthy: chunks of sweeps under a stopping rule.

The plain sampler runs a fixed ``n_sweeps`` per chain. Here every chain of a unit first runs
those ``n_sweeps`` (the same random streams as :func:`romap.inference.gibbs.gibbs`: without more
chunks the counts are identical), then the :class:`StoppingRule` is checked, and while it fails
every chain runs ``n_sweeps - burn_in`` more sweeps, up to ``max_sweeps`` per chain:

* **split R-hat** of every label indicator (:func:`~.convergence.split_rhat`, halves of each
  chain's kept sweeps) at most ``max_rhat``: the chains agree in distribution;
* **Monte Carlo standard error** of every marginal at most ``max_mcse``, by batch means: the kept
  sweeps of every chain are cut into batches of ``batch`` sweeps and the MCSE of a marginal is
  the standard deviation of its batch means over all chains' batches divided by the square
  root of their number (chains stuck in different modes give batches that disagree, so a large
  error: the rule needs both mixing and enough draws).

A unit that reaches the cap without the rule holding is reported unconverged (the CLI prints a
``warning:`` line). Block moves and tempering (``block_every``, ``n_temps``) run in every chunk,
as in the plain sampler.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from romap.errors import RomapError
from romap.inference.block_moves import BlockMover
from romap.inference.chains import Chain
from romap.inference.convergence import RHAT_THRESHOLD, split_rhat
from romap.inference.gibbs import make_sweeper
from romap.inference.result import label_counts
from romap.inference.starts import local_start, uses_local
from romap.inference.tempering import SweeperCache, beta_ladder
from romap.labels import N_LABELS
from romap.model.instance import HallwayInstance
from romap.model.model import RomapModel

#: Default largest Monte Carlo standard error of a marginal: two seeds' estimates of a
#: marginal then differ by more than 0.05 with probability about 0.5% (0.05 / (sqrt 2 x 0.0125)
#: = 2.8 standard deviations).
DEFAULT_MAX_MCSE = 0.0125
#: Sweeps per batch of the batch-means error (longer than the chains' autocorrelation where
#: they mix; where they do not, R-hat fails).
DEFAULT_BATCH = 100
#: Default cap of sweeps per chain, burn-in included (8x the plain sampler's 1,000).
DEFAULT_MAX_SWEEPS = 8000


@dataclass(frozen=True)
class StoppingRule:
    """When a unit's sampling stops (see the module docstring)."""

    max_rhat: float = RHAT_THRESHOLD
    max_mcse: float = DEFAULT_MAX_MCSE
    batch: int = DEFAULT_BATCH
    max_sweeps: int = DEFAULT_MAX_SWEEPS

    def check(self, n_sweeps: int, burn_in: int) -> None:
        if self.max_rhat < 1 or self.max_mcse <= 0 or self.batch < 1:
            msg = (f"need max_rhat >= 1, max_mcse > 0 and batch >= 1, got {self.max_rhat}, "
                   f"{self.max_mcse} and {self.batch}")
            raise RomapError(msg)
        if self.max_sweeps < n_sweeps or n_sweeps - burn_in < 2 * self.batch:
            msg = (f"need max_sweeps >= n_sweeps ({n_sweeps}) and at least two batches of "
                   f"{self.batch} kept sweeps, got max_sweeps={self.max_sweeps}, "
                   f"{n_sweeps - burn_in} kept")
            raise RomapError(msg)


@dataclass(frozen=True)
class SampledUnit:
    """One unit's sampled results: counts, marginals, best state, and how sampling ended."""

    counts: np.ndarray
    marginals: np.ndarray
    best_labels: np.ndarray
    rhat: np.ndarray
    mcse: np.ndarray
    sweeps: int
    converged: bool


class BatchCounts:
    """Label counts per chain and batch of kept sweeps (the β = 1 replica), the best state."""

    def __init__(self, n: int, n_chains: int, burn_in: int, batch: int, n_temps: int) -> None:
        self.n, self.burn_in, self.batch = n, burn_in, batch
        self.batches: list[list[np.ndarray]] = [[] for _ in range(n_chains)]
        self.partial = [np.zeros((n, N_LABELS), dtype=np.int64) for _ in range(n_chains)]
        self.counts = np.zeros((n, N_LABELS), dtype=np.int64)
        self.best = np.zeros(n, dtype=np.int8)
        self.best_energy = -np.inf
        self.swaps = np.zeros(max(n_temps - 1, 0), dtype=np.int64)
        self.swap_rounds = 0

    def record(self, inst: HallwayInstance, c: int, at: int, *, trace: np.ndarray,
               feats: np.ndarray, weights: np.ndarray) -> None:
        """Sweeps ``at .. at + len(trace) - 1`` of chain ``c`` (the :class:`Chain` protocol)."""
        del inst
        first = max(self.burn_in - at, 0)
        if first >= len(trace):
            return
        kept, sweep = trace[first:], at + first - self.burn_in  # kept index of kept[0]
        self.counts += label_counts(kept)
        e = feats[first:] @ weights
        j = int(np.argmax(e))
        if e[j] > self.best_energy:
            self.best_energy, self.best = float(e[j]), kept[j].copy()
        while len(kept):
            take = self.batch - sweep % self.batch
            self.partial[c] += label_counts(kept[:take])
            if len(kept) >= take:
                self.batches[c].append(self.partial[c])
                self.partial[c] = np.zeros((self.n, N_LABELS), dtype=np.int64)
            kept, sweep = kept[take:], sweep + take

    def diagnostics(self) -> tuple[np.ndarray, np.ndarray]:
        """(n,) split R-hat and (n,) largest batch-means MCSE over each segment's labels."""
        per_chain = min(len(b) for b in self.batches)
        half = per_chain // 2
        halves = np.stack([np.sum(b[lo : lo + half], axis=0) for b in self.batches
                           for lo in (0, per_chain - half)])
        rhat = split_rhat(halves, half * self.batch)
        means = np.stack([m for b in self.batches for m in b[:per_chain]]) / self.batch
        mcse = means.std(axis=0, ddof=1) / np.sqrt(len(means))
        return rhat, mcse.max(axis=1)


def sample_unit(model: RomapModel, inst: HallwayInstance, h: int, rule: StoppingRule, *,
                n_chains: int, n_sweeps: int, burn_in: int, seed: int, backend: str,
                start: str = "random", anneal: int = 0, n_temps: int = 1,
                min_beta: float = 0.3, swap_every: int = 10,
                block_every: int = 0, block_moves: str = "all") -> SampledUnit:
    """Sample unit ``inst`` (position ``h`` among the map's units, for the random streams)
    until ``rule`` holds or its cap is reached."""
    rule.check(n_sweeps, burn_in)
    acc = BatchCounts(inst.n, n_chains, burn_in, rule.batch, n_temps)
    sweepers = SweeperCache(model, lambda m: make_sweeper(m, inst, backend))
    mover = BlockMover(model, inst, block_moves) if block_every > 0 else None
    betas, local = beta_ladder(n_temps, min_beta), None
    chains = []
    for c in range(n_chains):
        chain = Chain(model, inst, sweepers, betas=betas, seed=seed, h=h, c=c, mover=mover,
                      block_every=block_every)
        if uses_local(start, c):
            local = local_start(model, inst) if local is None else local
            chain.set_start(local)
        chain.first_run(anneal, n_sweeps, swap_every, acc)
        chains.append(chain)
    done, chunk = n_sweeps, n_sweeps - burn_in
    while True:
        rhat, mcse = acc.diagnostics()
        ok = bool(np.all(rhat <= rule.max_rhat) and np.all(mcse <= rule.max_mcse))
        if ok or done >= rule.max_sweeps:
            break
        step = min(chunk, rule.max_sweeps - done)
        for chain in chains:
            chain.run(step, swap_every, acc)
        done += step
    total = acc.counts.sum(axis=1, keepdims=True)
    return SampledUnit(counts=acc.counts, marginals=acc.counts / total,
                       best_labels=acc.best, rhat=rhat, mcse=mcse, sweeps=done, converged=ok)


__all__ = ["DEFAULT_BATCH", "DEFAULT_MAX_MCSE", "DEFAULT_MAX_SWEEPS", "BatchCounts",
           "SampledUnit", "StoppingRule", "sample_unit"]
