"""The energy ``w · f`` of one given labelling in numba: what block moves need per proposal.

The Gibbs kernel (:mod:`romap.inference.kernel`) only computes a state's feature vector after a
sweep. Block moves (:mod:`romap.inference.block_moves`) need the energy of proposed labellings
many times per sweep; through the numpy model that costs 1-5 ms a proposal, which is why they
could not run often. :func:`state_features` builds the same kernel-layout feature vector from
scratch with the kernel's own helpers (:func:`~romap.inference.kernel_terms.local_features`,
:func:`~romap.inference.kernel_terms.sync`, the unit-wide variance), so a proposal costs
microseconds and gives what the kernel records after a sweep, bit for bit.
"""

# numba kernels take flat positional arrays by design.
# ruff: noqa: PLR0917

from __future__ import annotations

import numpy as np
from numba import njit

from romap import numba_cache
from romap.inference.kernel import KernelSweeper
from romap.inference.kernel_load import load_cached
from romap.inference.kernel_recess import recess_features as _recess_features
from romap.inference.kernel_terms import N_STATS
from romap.inference.kernel_terms import local_features as _local_features
from romap.inference.kernel_terms import sync as _sync
from romap.inference.kernel_terms import variance as _variance
from romap.model import layout
from romap.model.instance import HallwayInstance
from romap.model.model import RomapModel

numba_cache.configure()  # before any cache=True kernel is defined


@njit(cache=True, error_model="numpy")
def state_features(labels, len_table, a, b, phi, loglen, group, outward, moments, pairs, gptr,
                   members, p, dlogp, alogp, ew, sv, use_walls, rec_ends, jambs, use_recess, out):
    """Kernel-layout features of ``labels`` into ``out`` (arguments as the kernel's)."""
    n = labels.shape[0]
    ng = max(outward.shape[0], 1)
    _local_features(labels, len_table, pairs, group, out)
    if use_recess:
        _recess_features(labels, rec_ends, jambs, out)
    if not use_walls:
        return
    stats = np.zeros((ng, N_STATS))
    lines = np.zeros((ng, 4))
    has = np.zeros(ng, dtype=np.bool_)
    cache = np.zeros((ng, 4))
    tot = np.zeros(4)
    wstats = np.zeros((ng, 3))
    lists = np.zeros((2, max(n, 1)), dtype=np.int64)
    lgeo = np.zeros((2, 5, max(n, 1)))
    counts = np.zeros((ng, 2), dtype=np.int64)
    pos = np.full(n, -1, dtype=np.int64)
    _sync(labels, moments, outward, gptr, members, a, b, phi, loglen, p, ew, dlogp, alogp,
          stats, lines, has, cache, tot, wstats, lists, counts, pos, lgeo, out)
    out[20] = _variance(tot[1], tot[2], tot[3], sv)


class KernelEnergy:
    """``energy(labels)`` of one hallway under a kernel-supported model (numba)."""

    def __init__(self, model: RomapModel, inst: HallwayInstance) -> None:
        self.sweeper = KernelSweeper(model, inst)
        self.out = np.zeros(layout.N_KERNEL)
        self._loaded = False

    def features(self, labels: np.ndarray) -> np.ndarray:
        """The model's feature vector (its own order) of ``labels``."""
        s, inst = self.sweeper, self.sweeper.inst
        args = (np.ascontiguousarray(labels, dtype=np.int64), s.len_table, inst.a, inst.b,
                inst.phi, inst.log_lengths, inst.group, inst.outward, s.moments, inst.pairs,
                inst.group_ptr, inst.group_members, s.p, s.dlogp, s.alogp, s.ew, s.sv,
                s.use_walls, inst.recess.ends, inst.recess.jambs, s.use_recess, self.out)
        if not self._loaded:  # a warm cache without numba's registry refresh (kernel_load)
            load_cached(state_features, args)
            self._loaded = True
        state_features(*args)
        return self.out[s.index]

    def __call__(self, labels: np.ndarray) -> float:
        """``w · f`` of ``labels`` (the kernel-layout weights: the model's, rearranged)."""
        self.features(labels)
        return float(self.out @ self.sweeper.w)


__all__ = ["KernelEnergy", "state_features"]
