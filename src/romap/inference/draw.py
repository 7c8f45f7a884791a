"""Drawing one label from three energies with a pre-drawn uniform (shared by both samplers)."""

from __future__ import annotations

import math


def draw_label(e0: float, e1: float, e2: float, u: float) -> int:
    """Label ``l`` with probability ``exp(e_l) / Σ exp(e_j)``, by inverting the CDF at ``u``.

    ``u`` in [0, 1). Pure :mod:`math` so that the numba kernel compiles this same code.
    """
    m = max(e0, e1, e2)
    p0 = math.exp(e0 - m)
    p1 = math.exp(e1 - m)
    p2 = math.exp(e2 - m)
    t = u * (p0 + p1 + p2)
    if t < p0:
        return 0
    if t < p0 + p1:
        return 1
    return 2
