"""Generative sub-models whose log-likelihoods are the feature values of the templates.

Fitted on labelled training maps: a Gaussian (lengths, indentation; or its heavy-tailed
Student-t variant, see :class:`StudentT`) and a smoothed histogram (distance and angle to the Wall
line, which are far from Gaussian). All serialise to plain dicts.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

LOG_2PI = math.log(2.0 * math.pi)


@dataclass
class Gaussian:
    """Normal density with ``mean`` and standard deviation ``std`` (> 0)."""

    mean: float = 0.0
    std: float = 1.0

    @classmethod
    def fit(cls, values: np.ndarray, *, min_std: float, default: Gaussian | None = None
            ) -> Gaussian:
        """Maximum-likelihood fit; ``std`` floored at ``min_std``; ``default`` when empty."""
        values = np.asarray(values, dtype=float)
        if len(values) == 0:
            return default if default is not None else cls(0.0, max(1.0, min_std))
        std = float(values.std()) if len(values) > 1 else 0.0
        return cls(float(values.mean()), max(std, min_std))

    def logpdf(self, x: np.ndarray | float) -> np.ndarray | float:
        """Log density at ``x``."""
        z = (np.asarray(x, dtype=float) - self.mean) / self.std
        return -0.5 * z * z - math.log(self.std) - 0.5 * LOG_2PI

    def to_dict(self) -> dict:
        return {"mean": self.mean, "std": self.std}

    @classmethod
    def from_dict(cls, d: dict) -> Gaussian:
        """Inverse of :meth:`to_dict`; ValueError unless ``mean`` is finite and ``std`` finite
        and positive (a hand-edited file must not reach the log density)."""
        return cls(_finite(d["mean"], "Gaussian mean"), _positive(d["std"], "Gaussian std"))


@dataclass
class StudentT(Gaussian):
    """Student-t density with location ``mean``, scale ``std`` and ``nu`` degrees of freedom.

    Fitted exactly as :class:`Gaussian` (mean and std of the values; the scale is that std),
    only the tails differ: the log density falls like ``-(nu + 1) / 2 * log(z^2)`` instead of
    ``-z^2 / 2``, so values far outside the training range (wide doors, deep recesses) are not
    penalised without bound.
    """

    nu: float = 4.0

    @classmethod
    def fit(cls, values: np.ndarray, *, min_std: float, default: Gaussian | None = None,
            nu: float = 4.0) -> StudentT:
        """As :meth:`Gaussian.fit`, with ``nu`` degrees of freedom (default 4)."""
        g = Gaussian.fit(values, min_std=min_std, default=default)
        return cls(g.mean, g.std, float(nu))

    def log_const(self) -> float:
        """The log density at the location (``z = 0``)."""
        nu = self.nu
        return (math.lgamma(0.5 * (nu + 1.0)) - math.lgamma(0.5 * nu)
                - 0.5 * math.log(nu * math.pi) - math.log(self.std))

    def logpdf(self, x: np.ndarray | float) -> np.ndarray | float:
        """Log density at ``x``."""
        z = (np.asarray(x, dtype=float) - self.mean) / self.std
        return -0.5 * (self.nu + 1.0) * np.log1p(z * z / self.nu) + self.log_const()

    def to_dict(self) -> dict:
        return {"mean": self.mean, "std": self.std, "nu": self.nu}

    @classmethod
    def from_dict(cls, d: dict) -> StudentT:
        """Inverse of :meth:`to_dict`; ValueError unless as :meth:`Gaussian.from_dict` and
        ``nu`` finite and positive."""
        g = Gaussian.from_dict(d)
        return cls(g.mean, g.std, _positive(d["nu"], "Student-t nu"))


def location_scale(nu: float | None, values: np.ndarray, *, min_std: float,
                   default: Gaussian | None = None) -> Gaussian:
    """A fitted :class:`Gaussian` (``nu`` None) or :class:`StudentT` with ``nu`` dof."""
    if nu is None:
        return Gaussian.fit(values, min_std=min_std, default=default)
    return StudentT.fit(values, min_std=min_std, default=default, nu=nu)


def location_scale_from_dict(nu: float | None, d: dict) -> Gaussian:
    """Read what :func:`location_scale` fitted; ValueError when the file's family (a ``nu``
    key or not) is not the template's."""
    if (nu is None) != ("nu" not in d):
        want = "a Gaussian (no nu)" if nu is None else "a Student-t (with nu)"
        msg = f"expected {want} density, got {d!r}"
        raise ValueError(msg)
    return Gaussian.from_dict(d) if nu is None else StudentT.from_dict(d)


@dataclass
class Histogram:
    """Piecewise-constant log density on ``[lo, lo + width * len(logp))``; outside values are
    clamped to the first or last bin.

    ``logp`` are log probabilities per bin (not divided by the bin width).
    """

    lo: float
    width: float
    logp: np.ndarray

    @classmethod
    def fit(cls, values: np.ndarray, *, lo: float, hi: float, bins: int,
            pseudo_count: float = 0.5) -> Histogram:
        """Counts smoothed with the kernel ``[1, 2, 1] / 4`` plus ``pseudo_count`` per bin."""
        width = (hi - lo) / bins
        idx = np.clip(np.floor((np.asarray(values, float) - lo) / width), 0, bins - 1)
        counts = np.bincount(idx.astype(np.int64), minlength=bins).astype(float)
        padded = np.concatenate([counts[:1], counts, counts[-1:]])
        smooth = 0.25 * padded[:-2] + 0.5 * padded[1:-1] + 0.25 * padded[2:]
        smooth += pseudo_count
        return cls(float(lo), float(width), np.log(smooth / smooth.sum()))

    def bin_index(self, x: np.ndarray) -> np.ndarray:
        """Bin of each value (clamped): ``floor((x - lo) * (1 / width))`` (a multiplication,
        as in the numba kernel, so both give the same bins)."""
        idx = np.floor((np.asarray(x, float) - self.lo) * (1.0 / self.width))
        return np.clip(idx, 0, len(self.logp) - 1).astype(np.int64)

    def logpdf(self, x: np.ndarray) -> np.ndarray:
        """Log probability of the bin of each value."""
        return self.logp[self.bin_index(x)]

    def to_dict(self) -> dict:
        return {"lo": self.lo, "width": self.width, "logp": [float(v) for v in self.logp]}

    @classmethod
    def from_dict(cls, d: dict) -> Histogram:
        """Inverse of :meth:`to_dict`; ValueError unless ``lo`` is finite, ``width`` finite and
        positive and ``logp`` a non-empty list of finite numbers. (The bin count each template
        expects is checked by :meth:`romap.labeler.Labeler.load`.)"""
        lo, width = _finite(d["lo"], "histogram lo"), _positive(d["width"], "histogram width")
        logp = np.asarray(d["logp"], dtype=float)
        if logp.ndim != 1 or len(logp) < 1:
            msg = f"histogram logp must be a non-empty list of numbers, got {d['logp']!r}"
            raise ValueError(msg)
        if not np.all(np.isfinite(logp)):
            msg = "histogram logp values must be finite numbers"
            raise ValueError(msg)
        return cls(lo, width, logp)


def _finite(value: object, what: str) -> float:
    """``value`` as a float; ValueError naming ``what`` unless it is finite."""
    number = float(value)  # type: ignore[arg-type]
    if not math.isfinite(number):
        msg = f"{what} must be a finite number, got {number!r}"
        raise ValueError(msg)
    return number


def _positive(value: object, what: str) -> float:
    """``value`` as a float; ValueError naming ``what`` unless it is finite and positive."""
    number = float(value)  # type: ignore[arg-type]
    if not (math.isfinite(number) and number > 0):
        msg = f"{what} must be a finite positive number, got {number!r}"
        raise ValueError(msg)
    return number
