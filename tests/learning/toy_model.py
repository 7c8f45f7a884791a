"""A tiny log-linear chain model with a numpy Gibbs sampler, for testing the MCMC learner.

Labels of n segments on a line; features (K = 6): per label, the sum over segments labelled
so of an observation ``x_i`` (3 features), and per label the count of equal-label neighbour
pairs (3 features). Small enough to enumerate, rich enough to have couplings.
"""

from __future__ import annotations

import numpy as np

K = 6


class ToyChain:
    def __init__(self, x: np.ndarray, n_chains: int = 4) -> None:
        self.x = np.asarray(x, float)
        self.n = len(self.x)
        self.n_chains = n_chains

    def features(self, y: np.ndarray) -> np.ndarray:
        y = np.asarray(y)
        f = np.zeros(K)
        for label in range(3):
            f[label] = self.x[y == label].sum()
            f[3 + label] = np.sum((y[:-1] == label) & (y[1:] == label))
        return f

    def sample(self, weights: np.ndarray, state: np.ndarray | None, *, burn_in: int,
               n_samples: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
        rng = np.random.default_rng(seed)
        ys = rng.integers(0, 3, (self.n_chains, self.n)) if state is None else state.copy()
        out = []
        for sweep in range(burn_in + n_samples):
            for c in range(self.n_chains):
                for k in range(self.n):
                    energies = np.empty(3)
                    for label in range(3):
                        ys[c, k] = label
                        energies[label] = weights @ self.features(ys[c])
                    p = np.exp(energies - energies.max())
                    ys[c, k] = rng.choice(3, p=p / p.sum())
                if sweep >= burn_in:
                    out.append(self.features(ys[c]))
        return np.asarray(out), ys
