"""Exact inference by enumerating all 3^n labellings of a small hallway (tests, learning checks)."""

from __future__ import annotations

import itertools

import numpy as np
from scipy.special import logsumexp

from romap.errors import RomapError
from romap.labels import N_LABELS
from romap.model.instance import HallwayInstance
from romap.model.model import RomapModel
from romap.model.view import LabelView

#: Largest hallway enumerated (3^12 = 531,441 labellings).
MAX_EXACT_SEGMENTS = 12


def enumerate_features(model: RomapModel, inst: HallwayInstance) -> tuple[np.ndarray, np.ndarray]:
    """All labellings (3^n, n) and their feature vectors (3^n, F), labellings in lexicographic
    order (segment 0 slowest)."""
    if inst.n > MAX_EXACT_SEGMENTS:
        msg = f"exact enumeration limited to {MAX_EXACT_SEGMENTS} segments, got {inst.n}"
        raise RomapError(msg)
    labellings = np.array(list(itertools.product(range(N_LABELS), repeat=inst.n)),
                          dtype=np.int64).reshape(-1, inst.n)
    feats = np.stack([model.features(LabelView.create(inst, y)) for y in labellings])
    return labellings, feats


def exact_marginals(model: RomapModel, inst: HallwayInstance) -> tuple[np.ndarray, float]:
    """(n, 3) exact marginals ``p(y_k = l | x)`` and ``log Z`` of one hallway."""
    labellings, feats = enumerate_features(model, inst)
    logp = feats @ model.weights
    log_z = float(logsumexp(logp))
    p = np.exp(logp - log_z)
    marg = np.zeros((inst.n, N_LABELS))
    for lab in range(N_LABELS):
        marg[:, lab] = p @ (labellings == lab)
    return marg, log_z


def exact_mean_features(model: RomapModel, inst: HallwayInstance) -> np.ndarray:
    """``E_w[f]`` of one hallway by enumeration (the exact likelihood gradient term)."""
    _, feats = enumerate_features(model, inst)
    logp = feats @ model.weights
    p = np.exp(logp - logsumexp(logp))
    return p @ feats
