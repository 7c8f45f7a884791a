"""Numba terms of the recess-shape template (:mod:`romap.model.templates_recess`) for the kernel.

The recess features read label-independent arrays only (:mod:`romap.model.recess`), so a step's
terms are local: segment ``k``'s recess ends times the weight of its label, and one weight per
jamb pair it belongs to (as flat or as jamb). Weights sit at ``layout.RECESS`` in the kernel
layout: 3 for the recess ends, then 9 for the (flat, jamb) label pairs.
"""

# numba kernels take flat positional arrays by design.
# ruff: noqa: PLR0917

from __future__ import annotations

from numba import njit

from romap import numba_cache
from romap.model import layout

numba_cache.configure()  # before any cache=True kernel is defined
RECESS = layout.RECESS
JAMBS = layout.RECESS + 3


@njit(cache=True, error_model="numpy")
def recess_energy(k, labels, ends, ptr, partner, role, w, e):
    """Add the recess terms of ``y_k`` = W, D, O to ``e`` (3,)."""
    for lab in range(3):
        e[lab] += w[RECESS + lab] * ends[k]
    for t in range(ptr[k], ptr[k + 1]):
        ym = labels[partner[t]]
        if role[t] == 0:  # k is the flat, its partner the jamb
            for lab in range(3):
                e[lab] += w[JAMBS + 3 * lab + ym]
        else:  # k is the jamb of its partner
            for lab in range(3):
                e[lab] += w[JAMBS + 3 * ym + lab]


@njit(cache=True, error_model="numpy")
def recess_features(labels, ends, jambs, out):
    """Add the recess features of ``labels`` to ``out`` (kernel layout)."""
    for i in range(labels.shape[0]):
        out[RECESS + labels[i]] += ends[i]
    for q in range(jambs.shape[0]):
        out[JAMBS + 3 * labels[jambs[q, 0]] + labels[jambs[q, 1]]] += 1.0
