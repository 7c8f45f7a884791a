"""Tempered and annealed Gibbs sampling in the driver: the kernel is only given scaled weights.

The RO-Map's distribution is ``p(y) ∝ exp(w · f(y))``; every term of the kernel is linear in the
weights, so a sweeper built from weights ``β w`` samples the tempered ``p_β(y) ∝ exp(β w · f(y))``
(flatter for ``β < 1``: barriers between labellings are ``β`` times lower).

* **Annealed start**: the first sweeps of the burn-in run at ``β`` rising geometrically from
  :data:`ANNEAL_BETA0` to 1 in :data:`ANNEAL_STAGES` equal stages, so a chain leaves its random
  start through a flattened landscape instead of freezing in the nearest mode.
* **Parallel tempering** (replica exchange): each chain has replicas at ``β_0 = 1 > β_1 > ...``
  (:func:`beta_ladder`); after every block of sweeps, neighbouring replicas ``(r, r+1)`` swap
  states with probability ``min(1, exp((β_r - β_{r+1}) (E_{r+1} - E_r)))``, ``E = w · f`` the
  unscaled energy, which leaves every ``p_β`` invariant. Only the ``β = 1`` replica is kept.
"""

from __future__ import annotations

import copy
import math
from collections.abc import Callable

import numpy as np

from romap.errors import RomapError
from romap.model.model import RomapModel

#: First inverse temperature of an annealed start, and the number of stages to reach 1.
ANNEAL_BETA0, ANNEAL_STAGES = 0.2, 5
#: Default coldest-to-hottest ratio of a parallel-tempering ladder (hottest ``β``).
MIN_BETA = 0.3


def scaled_model(model: RomapModel, beta: float) -> RomapModel:
    """A shallow copy of ``model`` whose weights are ``beta`` times the model's."""
    out = copy.copy(model)
    out.weights = beta * np.asarray(model.weights, dtype=float)
    return out


def beta_ladder(n_temps: int, min_beta: float = MIN_BETA) -> np.ndarray:
    """(n_temps,) inverse temperatures, geometric from 1 down to ``min_beta``."""
    if n_temps < 1:
        msg = f"need at least one temperature, got n_temps={n_temps}"
        raise RomapError(msg)
    if not 0 < min_beta <= 1:
        msg = f"min_beta must be in (0, 1], got {min_beta}"
        raise RomapError(msg)
    if n_temps == 1:
        return np.ones(1)
    return min_beta ** (np.arange(n_temps) / (n_temps - 1))


def anneal_schedule(n_anneal: int) -> list[tuple[float, int]]:
    """``(beta, sweeps)`` stages of an annealed start of ``n_anneal`` sweeps (empty for 0)."""
    if n_anneal <= 0:
        return []
    stages = min(ANNEAL_STAGES, n_anneal)
    sizes = np.full(stages, n_anneal // stages)
    sizes[: n_anneal % stages] += 1
    betas = ANNEAL_BETA0 ** (1.0 - np.arange(stages) / stages)
    return [(float(b), int(s)) for b, s in zip(betas, sizes, strict=True)]


def swap_replicas(states: list[np.ndarray], energies: np.ndarray, betas: np.ndarray,
                  uniforms: np.ndarray, accepted: np.ndarray) -> None:
    """One pass of replica-exchange proposals over neighbouring pairs, in place.

    Args:
        states: per temperature slot, the (n,) labels (swapped as objects).
        energies: (R,) unscaled energies ``w · f`` of the states (swapped with them).
        betas: (R,) inverse temperatures of the slots.
        uniforms: (R - 1,) uniforms in [0, 1), one per pair.
        accepted: (R - 1,) counts of accepted swaps per pair (incremented).
    """
    for r in range(len(states) - 1):
        log_alpha = (betas[r] - betas[r + 1]) * (energies[r + 1] - energies[r])
        if log_alpha >= 0 or uniforms[r] < math.exp(log_alpha):
            states[r], states[r + 1] = states[r + 1], states[r]
            energies[r], energies[r + 1] = energies[r + 1], energies[r]
            accepted[r] += 1


class SweeperCache:
    """Sweepers of one hallway by inverse temperature (built once per ``beta``)."""

    def __init__(self, model: RomapModel, make: Callable[[RomapModel], object]) -> None:
        self.model, self.make = model, make
        self._by_beta: dict[float, object] = {}

    def __call__(self, beta: float) -> object:
        if beta not in self._by_beta:
            self._by_beta[beta] = self.make(self.model if beta == 1.0
                                            else scaled_model(self.model, beta))
        return self._by_beta[beta]
