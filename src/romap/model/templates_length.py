"""Segment length with a Door sub-model that admits double-width doors (``length_d``).

The paper's length feature scores a Door's natural-log length under one Gaussian fitted on the
training Doors. The shared maps have single doors only (0.5-1.34 m), so a double door (twice as
wide: log-length + log 2) sits several standard deviations out and is labelled Wall or Other:
the paper's failure on its fifth building (Figure 3). :class:`SegmentLengthDouble` scores Doors
under a two-component mixture with one width ``μ`` and spread ``σ``:
``(1 - π) N(x; μ, σ) + π N(x; μ + log 2, σ)``, fitted by EM with the share ``π`` fixed
beforehand (:data:`DOUBLE_SHARE`; training data may have no double doors at all, and then EM
would drive a free share to 0 and forget that they exist). Walls and Others keep the Gaussian.
The numba kernel reads the per-segment table, so it needs no change.
"""

from __future__ import annotations

import math

import numpy as np

from romap.labels import Label
from romap.model.submodels import Gaussian
from romap.model.template import register_template
from romap.model.templates_local import MIN_LOG_LENGTH_STD, SegmentLength
from romap.model.view import LabelView

#: Prior share of double-width doors (fixed beforehand, not fitted: see the module docstring).
DOUBLE_SHARE = 0.2
#: Width ratio of a double door to a single one.
DOUBLE_SHIFT = math.log(2.0)
EM_ITERATIONS = 50
DOOR = int(Label.DOOR)


def mixture_logpdf(x: np.ndarray | float, single: Gaussian, share: float) -> np.ndarray:
    """Log density of ``(1 - share) N(x; μ, σ) + share N(x; μ + log 2, σ)``."""
    x = np.asarray(x, dtype=float)
    a = math.log1p(-share) + single.logpdf(x)
    b = math.log(share) + single.logpdf(x - DOUBLE_SHIFT)
    return np.logaddexp(a, b)


def fit_single_width(x: np.ndarray, share: float, default: Gaussian) -> Gaussian:
    """EM for ``μ, σ`` of the mixture with the share fixed (``default`` without data)."""
    if len(x) == 0:
        return default
    g = Gaussian.fit(x, min_std=MIN_LOG_LENGTH_STD)
    for _ in range(EM_ITERATIONS):
        a = math.log1p(-share) + g.logpdf(x)
        b = math.log(share) + g.logpdf(x - DOUBLE_SHIFT)
        r = np.exp(b - np.logaddexp(a, b))  # responsibility of the double component
        single = x - r * DOUBLE_SHIFT  # each door's single-width log-length, in expectation
        mean = float(np.mean(single))
        var = float(np.mean((1 - r) * (x - mean) ** 2 + r * (x - DOUBLE_SHIFT - mean) ** 2))
        g = Gaussian(mean, max(math.sqrt(var), MIN_LOG_LENGTH_STD))
    return g


@register_template
class SegmentLengthDouble(SegmentLength):
    """:class:`SegmentLength` whose Door column is the single/double width mixture."""

    name = "length_d"

    def __init__(self) -> None:
        super().__init__()
        self.double_share = DOUBLE_SHARE

    def fit(self, views: list[LabelView]) -> None:
        super().fit(views)
        logs = np.concatenate([v.inst.log_lengths for v in views])
        labels = np.concatenate([v.labels for v in views])
        self.models[DOOR] = fit_single_width(logs[labels == DOOR], self.double_share,
                                             self.models[DOOR])

    def _logpdf(self, lab: int, x: np.ndarray | float) -> np.ndarray:
        if lab == DOOR:
            return mixture_logpdf(x, self.models[DOOR], self.double_share)
        return np.asarray(self.models[lab].logpdf(x))

    def table(self, view: LabelView) -> np.ndarray:
        x = view.inst.log_lengths
        return np.stack([self._logpdf(lab, x) for lab in range(len(self.models))], axis=1)

    def local(self, view: LabelView, k: int) -> np.ndarray:
        out = np.zeros(len(self.models))
        lab = view.labels[k]
        out[lab] = float(self._logpdf(lab, view.inst.log_lengths[k]))
        return out

    def get_params(self) -> dict:
        return {**super().get_params(), "double_share": self.double_share}

    def set_params(self, params: dict) -> None:
        super().set_params(params)
        share = float(params.get("double_share", DOUBLE_SHARE))
        if not 0.0 < share < 1.0:
            msg = f"double_share must be in (0, 1), got {share}"
            raise ValueError(msg)
        self.double_share = share


__all__ = ["DOUBLE_SHARE", "SegmentLengthDouble", "fit_single_width", "mixture_logpdf"]
