"""What the Gibbs driver returns, and the running sums it is built from (β = 1 replicas)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from romap.inference.convergence import RHAT_THRESHOLD, split_rhat
from romap.labels import N_LABELS
from romap.model.instance import HallwayInstance


@dataclass
class GibbsResult:
    """Output of :func:`gibbs`, indexed like the map's segments.

    Attributes:
        labels: (N,) int8 final labels (``decision``: most frequent, or best kept state).
        counts: (N, 3) how often each label was kept.
        marginals: (N, 3) counts / number of kept samples.
        energy: (n_chains, n_sweeps) ``w · f`` of the whole map after every sweep (β = 1).
        mean_features: (F,) map feature vector averaged over kept samples of all chains.
        sample_features: (n_chains * n_kept, F) per kept sample, chain-major; None unless asked.
        final_labels: (n_chains, N) state of each chain at the end.
        rhat: (N,) split R-hat of each segment's label indicators (1.0 with a single chain
            and fewer than 4 kept sweeps: nothing to compare).
        best_labels: (N,) int8 the kept state of highest energy, per hallway.
        swap_rate: (n_temps - 1,) accepted share of replica swaps per neighbouring pair.
    """

    labels: np.ndarray
    counts: np.ndarray
    marginals: np.ndarray
    energy: np.ndarray
    mean_features: np.ndarray
    sample_features: np.ndarray | None
    final_labels: np.ndarray
    rhat: np.ndarray
    best_labels: np.ndarray
    swap_rate: np.ndarray

    @property
    def converged(self) -> bool:
        """True when every segment's R-hat is within the threshold."""
        return bool(np.all(self.rhat <= RHAT_THRESHOLD))


def label_counts(trace: np.ndarray) -> np.ndarray:
    """(n, 3) how often each segment (column of the (sweeps, n) ``trace``) holds each label:
    one ``bincount`` over ``label + 3 * column`` instead of a comparison per label."""
    n = trace.shape[1]
    if len(trace) == 0:
        return np.zeros((n, N_LABELS), dtype=np.int64)
    codes = trace.astype(np.int64) + N_LABELS * np.arange(n)
    return np.bincount(codes.ravel(), minlength=N_LABELS * n).reshape(n, N_LABELS)


class SampleAccumulator:
    """Counts, per-half counts (for R-hat), energies, features and best states of the β = 1
    replicas, over all hallways."""

    def __init__(self, n: int, n_chains: int, n_sweeps: int, burn_in: int, *,
                 n_features: int, n_temps: int) -> None:
        self.burn_in, n_kept = burn_in, n_sweeps - burn_in
        self.half = n_kept // 2
        self.counts = np.zeros((n, N_LABELS), dtype=np.int64)
        self.half_counts = np.zeros((2 * n_chains, n, N_LABELS), dtype=np.int64)
        self.energy = np.zeros((n_chains, n_sweeps))
        self.sample_feats = np.zeros((n_chains, n_kept, n_features))
        self.final = np.zeros((n_chains, n), dtype=np.int8)
        self.best = np.zeros(n, dtype=np.int8)
        self.best_energy = -np.inf
        self.swaps = np.zeros(max(n_temps - 1, 0), dtype=np.int64)
        self.swap_rounds = 0

    def record(self, inst: HallwayInstance, c: int, at: int, *, trace: np.ndarray,
               feats: np.ndarray, weights: np.ndarray) -> None:
        """Sweeps ``at .. at + len(trace) - 1`` of chain ``c`` (β = 1 replica) on ``inst``."""
        size = len(trace)
        e = feats @ weights
        self.energy[c, at : at + size] += e
        first = max(self.burn_in - at, 0)
        if first >= size:
            return
        kept = trace[first:]
        lo = at + first - self.burn_in  # kept-sample index of kept[0]
        n_kept = self.sample_feats.shape[1]
        # kept samples lo.. in order: the first half is a leading slice, the second a trailing
        first_half = kept[: max(min(self.half - lo, len(kept)), 0)]
        second_half = kept[max(n_kept - self.half - lo, 0) :]
        self.counts[inst.index] += label_counts(kept)
        self.half_counts[2 * c, inst.index] += label_counts(first_half)
        self.half_counts[2 * c + 1, inst.index] += label_counts(second_half)
        self.sample_feats[c, lo : lo + len(kept)] += feats[first:]
        j = int(np.argmax(e[first:]))
        if e[first + j] > self.best_energy:
            self.best_energy = float(e[first + j])
            self.best[inst.index] = kept[j]

    def close_hallway(self, inst: HallwayInstance) -> None:
        """Start the best-state search of the next hallway."""
        del inst
        self.best_energy = -np.inf

    def result(self, decision: str, keep_samples: bool, n_kept: int) -> GibbsResult:
        n_chains = self.energy.shape[0]
        total = n_chains * n_kept
        counts_labels = np.argmax(self.counts, axis=1).astype(np.int8)
        feats = self.sample_feats.reshape(total, -1)
        rounds = max(self.swap_rounds, 1)
        return GibbsResult(
            labels=counts_labels if decision == "counts" else self.best.copy(),
            counts=self.counts,
            marginals=self.counts / total,
            energy=self.energy,
            mean_features=feats.mean(axis=0),
            sample_features=feats if keep_samples else None,
            final_labels=self.final,
            rhat=split_rhat(self.half_counts, self.half),
            best_labels=self.best,
            swap_rate=self.swaps / rounds,
        )
