"""Exact log-likelihood and gradient by enumerating every labelling of tiny maps.

For testing the MCMC learner (and the model's features): with ``F_j`` the (3^n, K) feature
vectors of every labelling of map ``j`` and ``t_j`` those of its true labelling,

    L(w) = sum_j [ -w·t_j + logsumexp(F_j w) ] + |w|^2 / (2 sigma^2),
    dL/dw = sum_j [ softmax(F_j w)·F_j - t_j ] + w / sigma^2.

Feasible only for a handful of segments (3^8 = 6561 labellings).
"""

from __future__ import annotations

import itertools
from collections.abc import Callable, Sequence

import numpy as np
from scipy.special import logsumexp

from romap.labels import N_LABELS

#: Refuse to enumerate more labellings than this.
MAX_LABELLINGS = 3**10


def all_labellings(n: int) -> np.ndarray:
    """(3^n, n) int8 array of every labelling of ``n`` segments, in lexicographic order."""
    if N_LABELS**n > MAX_LABELLINGS:
        msg = f"{n} segments have {N_LABELS ** n} labellings, more than {MAX_LABELLINGS}"
        raise ValueError(msg)
    return np.array(list(itertools.product(range(N_LABELS), repeat=n)),
                    dtype=np.int8).reshape(-1, n)


def feature_table(features: Callable[[np.ndarray], np.ndarray], n: int) -> np.ndarray:
    """(3^n, K) feature vectors ``features(labels)`` of every labelling of ``n`` segments."""
    return np.array([features(y) for y in all_labellings(n)], dtype=float)


def exact_objective(tables: Sequence[np.ndarray], truths: Sequence[np.ndarray], w: np.ndarray,
                    sigma: float) -> tuple[float, np.ndarray]:
    """``L(w)`` and its gradient from full feature tables (see the module docstring)."""
    w = np.asarray(w, float)
    value = float(w @ w) / (2.0 * sigma**2)
    grad = w / sigma**2
    for table, t in zip(tables, truths, strict=True):
        logits = table @ w
        lse = float(logsumexp(logits))
        value += lse - float(w @ t)
        grad = grad + np.exp(logits - lse) @ table - t
    return value, grad


def exact_expectation(table: np.ndarray, w: np.ndarray) -> np.ndarray:
    """``E_w[f]`` of one map from its feature table."""
    logits = table @ np.asarray(w, float)
    return np.exp(logits - logsumexp(logits)) @ table
