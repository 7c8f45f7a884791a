"""Drawing one label from three energies with a pre-drawn uniform (shared by both samplers)."""

from __future__ import annotations

import math


def label_cdf(e0: float, e1: float, e2: float) -> tuple[float, float, float]:
    """Unnormalised cumulative weights ``(p0, p0 + p1, p0 + p1 + p2)``, ``p_l = exp(e_l - max)``.

    Split from :func:`draw_label` so that the numba kernel can keep them for a later draw.
    """
    m = max(e0, e1, e2)
    p0 = math.exp(e0 - m)
    p1 = math.exp(e1 - m)
    p2 = math.exp(e2 - m)
    c1 = p0 + p1
    return p0, c1, c1 + p2


def draw_from_cdf(c0: float, c1: float, c2: float, u: float) -> int:
    """The label whose interval of ``[0, c2)`` contains ``u * c2`` (``u`` in [0, 1))."""
    t = u * c2
    if t < c0:
        return 0
    if t < c1:
        return 1
    return 2


def draw_label(e0: float, e1: float, e2: float, u: float) -> int:
    """Label ``l`` with probability ``exp(e_l) / Σ exp(e_j)``, by inverting the CDF at ``u``.

    ``u`` in [0, 1). Pure :mod:`math` so that the numba kernel compiles this same code.
    """
    c0, c1, c2 = label_cdf(e0, e1, e2)
    return draw_from_cdf(c0, c1, c2, u)
