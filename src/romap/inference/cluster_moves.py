"""Relabel a connected cluster of equally labelled neighbours at once (a Metropolis move).

Rooms seen by a real robot hold many short pieces (clutter, door leaves, furniture) joined by
neighbour pairs. The pair weights make equal labels on neighbours cheap, so a chain that
starts with such a cluster labelled Door stays there even when the same cluster labelled Other
or Wall is tens of nats better: single-site Gibbs must pass through a mixed, worse state
(seeds 2 vs 3 on Freiburg 079: chains of one room 90 nats apart, marginals 0.5/0.5 between
seeds; docs/sampler.md).

The move: pick a segment ``s`` uniformly; ``C`` is the connected component of the neighbour
graph (:attr:`HallwayInstance.pairs`) among segments labelled like ``s``; propose giving all of
``C`` one of the two other labels, uniformly. From the proposal the same move gives the state
back only if ``C`` is again a whole component (no neighbour of ``C`` already holds the new
label); then the forward and the reverse are chosen with the same probability ``|C| / n x 1/2``
(symmetric) and the proposal is accepted with ``min(1, exp(E' - E))``; otherwise it is refused
(the reverse is impossible, so detailed balance requires it).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from romap.labels import N_LABELS
from romap.model.instance import HallwayInstance


def same_label_component(inst: HallwayInstance, labels: np.ndarray, seed: int) -> np.ndarray:
    """Sorted segments of the neighbour-graph component of ``seed`` among equal labels."""
    label = labels[seed]
    seen = {int(seed)}
    todo = [int(seed)]
    while todo:
        k = todo.pop()
        for j in inst.neighbours(k).tolist():
            if j not in seen and labels[j] == label:
                seen.add(j)
                todo.append(j)
    return np.array(sorted(seen), dtype=np.int64)


def touches_label(inst: HallwayInstance, labels: np.ndarray, cluster: np.ndarray,
                  label: int) -> bool:
    """Whether a segment outside ``cluster`` next to one inside holds ``label``."""
    inside = set(cluster.tolist())
    return any(labels[j] == label and int(j) not in inside
               for k in cluster for j in inst.neighbours(int(k)))


def cluster_move(inst: HallwayInstance, energy_of: Callable[[np.ndarray], float],
                 labels: np.ndarray, energy: float, rng: np.random.Generator) -> tuple[float, bool]:
    """One cluster proposal on ``labels`` (in place when accepted): (new energy, accepted)."""
    pick, which, u = rng.random(), rng.random(), rng.random()
    seed = int(pick * inst.n)
    cluster = same_label_component(inst, labels, seed)
    new = (int(labels[seed]) + 1 + int(which * (N_LABELS - 1))) % N_LABELS
    if touches_label(inst, labels, cluster, new):
        return energy, False
    proposal = labels.copy()
    proposal[cluster] = new
    e_new = energy_of(proposal)
    log_alpha = e_new - energy
    if log_alpha >= 0 or u < np.exp(log_alpha):
        labels[:] = proposal
        return e_new, True
    return energy, False


__all__ = ["cluster_move", "same_label_component", "touches_label"]
