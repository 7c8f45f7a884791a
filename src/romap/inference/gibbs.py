"""Gibbs sampling of a map's labels: chains, burn-in, kept samples, marginals by counting.

Each hallway (and the group of loose segments) is an independent Markov network, sampled on its
own. A chain starts from uniformly random labels and runs ``n_sweeps`` systematic-scan sweeps
(every segment once per sweep, in index order); the states after sweeps ``burn_in .. n_sweeps-1``
are kept. The most probable label of a segment is the one counted most often over the kept
states of all chains (as in the paper), ties going to the lower label (W < D < O).

Random numbers come from ``np.random.SeedSequence(seed, spawn_key=(hallway_position, chain))``:
initial labels, then uniforms for blocks of sweeps, so results depend only on the seed and not
on the backend (``numpy`` reference or ``numba`` kernel draw the same samples).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from romap.errors import RomapError
from romap.labels import N_LABELS
from romap.model.instance import HallwayInstance, build_instances
from romap.model.model import RomapModel
from romap.segment_map import SegmentMap

#: Uniforms drawn at once (per chain) are about this many numbers (bounds memory).
BLOCK_NUMBERS = 1 << 20

SweepFn = Callable[[np.ndarray, np.ndarray], tuple[np.ndarray, np.ndarray]]


@dataclass
class GibbsResult:
    """Output of :func:`gibbs`, indexed like the map's segments.

    Attributes:
        labels: (N,) int8 most frequent label over kept samples.
        counts: (N, 3) how often each label was kept.
        marginals: (N, 3) counts / number of kept samples.
        energy: (n_chains, n_sweeps) ``w · f`` of the whole map after every sweep.
        mean_features: (F,) map feature vector averaged over kept samples of all chains.
        sample_features: (n_chains * n_kept, F) per kept sample, chain-major; None unless asked.
        final_labels: (n_chains, N) state of each chain at the end.
    """

    labels: np.ndarray
    counts: np.ndarray
    marginals: np.ndarray
    energy: np.ndarray
    mean_features: np.ndarray
    sample_features: np.ndarray | None
    final_labels: np.ndarray


def _check(n_chains: int, n_sweeps: int, burn_in: int) -> None:
    if n_chains < 1 or n_sweeps < 1 or not 0 <= burn_in < n_sweeps:
        msg = (f"need n_chains >= 1 and 0 <= burn_in < n_sweeps, got n_chains={n_chains}, "
               f"n_sweeps={n_sweeps}, burn_in={burn_in}")
        raise RomapError(msg)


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
          keep_samples: bool = False, init: np.ndarray | None = None) -> GibbsResult:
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
        init: optional (N,) initial labels for every chain (e.g. the true labels when
            estimating the likelihood gradient); random initial labels are still drawn so the
            uniforms are the same with or without it.
    """
    _check(n_chains, n_sweeps, burn_in)
    backend = resolve_backend(model, backend)
    for t in model.templates:
        t.check_fitted()
    n, n_kept = len(seg_map), n_sweeps - burn_in
    if init is not None:
        init = np.asarray(init)
        if init.shape != (n,) or not np.all((init >= 0) & (init < N_LABELS)):
            msg = f"init must hold {n} labels in 0..2, got shape {init.shape}"
            raise RomapError(msg)
    counts = np.zeros((n, N_LABELS), dtype=np.int64)
    energy = np.zeros((n_chains, n_sweeps))
    sample_feats = np.zeros((n_chains, n_kept, model.n_features))
    final = np.zeros((n_chains, n), dtype=np.int8)
    for h, inst in enumerate(build_instances(seg_map)):
        sweeper = make_sweeper(model, inst, backend)
        block = max(1, BLOCK_NUMBERS // max(inst.n, 1))
        for c in range(n_chains):
            rng = np.random.default_rng(np.random.SeedSequence(seed, spawn_key=(h, c)))
            labels = rng.integers(0, N_LABELS, size=inst.n).astype(np.int64)
            if init is not None:
                labels = init[inst.index].astype(np.int64)
            done = 0
            while done < n_sweeps:
                size = min(block, n_sweeps - done)
                trace, feats = sweeper(labels, rng.random((size, inst.n)))
                energy[c, done : done + size] += feats @ model.weights
                first = max(burn_in - done, 0)
                if first < size:
                    kept = trace[first:]
                    for lab in range(N_LABELS):
                        counts[inst.index, lab] += (kept == lab).sum(axis=0)
                    lo = done + first - burn_in
                    sample_feats[c, lo : lo + size - first] += feats[first:]
                done += size
            final[c, inst.index] = labels
    total = n_chains * n_kept
    return GibbsResult(
        labels=np.argmax(counts, axis=1).astype(np.int8),
        counts=counts,
        marginals=counts / total,
        energy=energy,
        mean_features=sample_feats.reshape(total, -1).mean(axis=0),
        sample_features=sample_feats.reshape(total, -1) if keep_samples else None,
        final_labels=final,
    )
