"""Energies of every labelling of a small unit in numba: exact marginals without sampling.

A unit of ``n`` segments has ``3^n`` labellings. :func:`enumerate_energies` visits them in
lexicographic order (segment 0 the slowest digit, as :func:`romap.inference.exact
.enumerate_features`) and computes each one's ``w · f`` with
:func:`~romap.inference.kernel_energy.state_features`, the kernel's own feature code (Wall
objects and every built-in template included), so a 10-segment unit (59,049 labellings) costs
tens of milliseconds instead of minutes through the numpy model.
"""

# numba kernels take flat positional arrays by design.
# ruff: noqa: PLR0917

from __future__ import annotations

import numpy as np
from numba import njit

from romap import numba_cache
from romap.inference.kernel import KernelSweeper
from romap.inference.kernel_energy import state_features
from romap.labels import N_LABELS
from romap.model import layout
from romap.model.instance import HallwayInstance
from romap.model.model import RomapModel

numba_cache.configure()  # before any cache=True kernel is defined


@njit(cache=True, error_model="numpy")
def enumerate_energies(n_states, w, len_table, a, b, phi, loglen, group, outward, moments,
                       pairs, gptr, members, p, dlogp, alogp, ew, sv, use_walls, rec_ends, jambs,
                       use_recess, energies):
    """``energies[code] = w · f(labels(code))`` for ``code`` in ``0 .. n_states - 1``, where
    ``labels(code)`` is ``code`` written in base 3 with segment 0 the most significant digit."""
    n = len_table.shape[0]
    labels = np.zeros(n, dtype=np.int64)
    out = np.zeros(w.shape[0])
    for code in range(n_states):
        rest = code
        for k in range(n - 1, -1, -1):
            labels[k] = rest % 3
            rest //= 3
        for q in range(out.shape[0]):
            out[q] = 0.0
        state_features(labels, len_table, a, b, phi, loglen, group, outward, moments, pairs,
                       gptr, members, p, dlogp, alogp, ew, sv, use_walls, rec_ends, jambs,
                       use_recess, out)
        e = 0.0
        for q in range(out.shape[0]):
            e += out[q] * w[q]
        energies[code] = e


def kernel_energies(model: RomapModel, inst: HallwayInstance) -> np.ndarray:
    """(3^n,) ``w · f`` of every labelling of ``inst`` in lexicographic order (numba)."""
    s = KernelSweeper(model, inst)
    n_states = N_LABELS ** inst.n
    energies = np.zeros(n_states)
    assert s.w.shape[0] == layout.N_KERNEL
    enumerate_energies(n_states, s.w, s.len_table, inst.a, inst.b, inst.phi, inst.log_lengths,
                       inst.group, inst.outward, s.moments, inst.pairs, inst.group_ptr,
                       inst.group_members, s.p, s.dlogp, s.alogp, s.ew, s.sv, s.use_walls,
                       inst.recess.ends, inst.recess.jambs, s.use_recess, energies)
    return energies


__all__ = ["enumerate_energies", "kernel_energies"]
