"""Persistent Gibbs chains on RO-Map training maps: the sampler MCMC maximum likelihood needs.

Adapts :class:`~romap.model.model.RomapModel` to :class:`~romap.learning.mcmc_ml.ChainSampler`.
Each training map is split into its independent hallways (:func:`build_instances`); every
hallway runs ``n_chains`` chains with the model's sweeper (numba kernel when available), and a
sample of the map is the sum of its hallways' feature vectors after the same sweep. The state
kept between rounds is the last labelling of every chain, so chains persist across weight
updates (persistent contrastive style), and only the first round starts from random labels.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from romap.inference.gibbs import make_sweeper, resolve_backend
from romap.labels import N_LABELS
from romap.model.instance import HallwayInstance, build_instances
from romap.model.model import RomapModel
from romap.segment_map import SegmentMap


class RomapChainSampler:
    """Feature samples of training maps under a model's templates at any weights.

    Args:
        model: a model whose sub-models are fitted; its ``weights`` are overwritten per call.
        maps: labelled training maps.
        n_chains: chains per hallway (default 4).
        backend: ``auto``, ``numba`` or ``numpy`` (see :func:`resolve_backend`).
    """

    def __init__(self, model: RomapModel, maps: Sequence[SegmentMap], n_chains: int = 4,
                 backend: str = "auto") -> None:
        self.model = model
        self.maps = list(maps)
        self.n_chains = n_chains
        self.backend = resolve_backend(model, backend)
        self.instances: list[list[HallwayInstance]] = [build_instances(m) for m in self.maps]

    def true_features(self) -> list[np.ndarray]:
        """``f(x_j, y_j)`` of every training map under its true labels."""
        return [self.model.map_features(m) for m in self.maps]

    def __call__(self, j: int, weights: np.ndarray, state: object | None, *, burn_in: int,
                 n_samples: int, seed: int) -> tuple[np.ndarray, object]:
        """Run ``burn_in + n_samples`` sweeps of every chain of map ``j``; see ChainSampler."""
        self.model.weights = np.asarray(weights, dtype=float).copy()
        n_feat = self.model.n_features
        total = np.zeros((self.n_chains, n_samples, n_feat))
        previous = state if isinstance(state, list) else None
        new_state: list[np.ndarray] = []
        for h, inst in enumerate(self.instances[j]):
            sweeper = make_sweeper(self.model, inst, self.backend)
            chains = np.zeros((self.n_chains, inst.n), dtype=np.int64)
            for c in range(self.n_chains):
                rng = np.random.default_rng(np.random.SeedSequence(seed, spawn_key=(h, c)))
                if previous is None:
                    labels = rng.integers(0, N_LABELS, size=inst.n).astype(np.int64)
                else:
                    labels = previous[h][c].copy()
                _, feats = sweeper(labels, rng.random((burn_in + n_samples, inst.n)))
                total[c] += feats[burn_in:]
                chains[c] = labels
            new_state.append(chains)
        return total.reshape(-1, n_feat), new_state
