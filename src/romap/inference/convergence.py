"""Convergence check of several Gibbs chains: split R-hat of the label indicators.

For every segment ``k`` and label ``l`` the indicator ``[y_k = l]`` is a 0/1 series per chain
over the kept sweeps. Each chain's kept sweeps are split into a first and a second half (split
R-hat, Gelman et al., *Bayesian Data Analysis* 3rd ed., section 11.4), giving ``2 M``
half-chains of ``n`` draws. With ``W`` the mean within-half variance and ``B / n`` the variance of
the half means, ``R-hat = sqrt(((n - 1) / n W + B / n) / W)``.

A 0/1 series is summarised exactly by its count, so the check needs only per half-chain label
counts (no stored traces): mean ``p = c / n`` and unbiased variance ``p (1 - p) n / (n - 1)``.
Conventions where the formula is undefined: every half constant at the same label gives 1.0
(the chains agree); constant halves that disagree give ``inf`` (they never mix).

A segment's R-hat is the largest over its three labels; a map fails the check when any segment
exceeds :data:`RHAT_THRESHOLD`.
"""

from __future__ import annotations

import sys
import warnings
from collections.abc import Iterator
from contextlib import contextmanager

import numpy as np

#: Largest R-hat accepted (fixed beforehand; 1.05 is a common, strict-enough choice for
#: indicator quantities, between the 1.1 of Gelman & Rubin and the 1.01 of Vehtari et al.).
RHAT_THRESHOLD = 1.05


#: At most this many convergence warnings of one run are printed one per line; more are
#: summed up in one line (a building of 50 rooms must not bury its summary).
MAX_CONVERGENCE_LINES = 3


class SamplerConvergenceWarning(UserWarning):
    """The chains of a labelling disagree (R-hat above :data:`RHAT_THRESHOLD`); ``where``
    names the unit, ``n_bad`` of ``n_segments`` segments failed."""

    def __init__(self, message: str, where: str = "", n_bad: int = 0,
                 n_segments: int = 0) -> None:
        super().__init__(message)
        self.where, self.n_bad, self.n_segments = where, n_bad, n_segments


def split_rhat(half_counts: np.ndarray, n_per_half: int) -> np.ndarray:
    """(N,) split R-hat of each segment from label counts per half-chain.

    Args:
        half_counts: (H, N, L) how often each label was kept in each of ``H >= 2`` half-chains.
        n_per_half: draws per half-chain (every row of ``half_counts`` sums to it).

    Returns:
        (N,) the largest R-hat over the labels of each segment (1.0 when ``n_per_half < 2``:
        nothing to compare).
    """
    h, n_seg, _ = half_counts.shape
    if h < 2 or n_per_half < 2:
        return np.ones(n_seg)
    n = float(n_per_half)
    p = half_counts / n  # (H, N, L) half means
    within = (p * (1.0 - p) * n / (n - 1.0)).mean(axis=0)  # W
    between_n = p.var(axis=0, ddof=1)  # B / n
    pooled = (n - 1.0) / n * within + between_n
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = np.where(within > 0, pooled / np.where(within > 0, within, 1.0),
                         np.where(between_n > 0, np.inf, 1.0))
    return np.sqrt(ratio).max(axis=1)


def convergence_message(rhat: np.ndarray, where: str = "") -> str | None:
    """One line describing a failed check (None when every segment passes)."""
    bad = np.flatnonzero(~(rhat <= RHAT_THRESHOLD))
    if len(bad) == 0:
        return None
    prefix = f"{where}: " if where else ""
    return (f"{prefix}Gibbs chains disagree on {len(bad)} of {len(rhat)} segments (largest "
            f"R-hat {float(np.max(rhat[bad])):.3g} > {RHAT_THRESHOLD}); their labels and "
            "marginals depend on the seed: add chains or block moves (--chains, --block-every)")


def warn_if_unconverged(rhat: np.ndarray, where: str = "") -> None:
    """Issue a :class:`SamplerConvergenceWarning` when the check fails."""
    message = convergence_message(rhat, where)
    if message is not None:
        n_bad = int(np.count_nonzero(~(rhat <= RHAT_THRESHOLD)))
        warnings.warn(SamplerConvergenceWarning(message, where, n_bad, len(rhat)),
                      stacklevel=3)


def convergence_summary(notes: list[SamplerConvergenceWarning]) -> str:
    """One line for many failed checks: how many units and segments, the worst units first."""
    worst = sorted(notes, key=lambda w: -w.n_bad)
    names = ", ".join(f"{w.where or 'map'} ({w.n_bad} of {w.n_segments})" for w in worst[:5])
    more = f" and {len(notes) - 5} more" if len(notes) > 5 else ""
    return (f"Gibbs chains disagree in {len(notes)} labelling units on "
            f"{sum(w.n_bad for w in notes)} of {sum(w.n_segments for w in notes)} of their "
            f"segments (R-hat > {RHAT_THRESHOLD}; most: {names}{more}); their labels and "
            "marginals depend on the seed: add chains or block moves (--chains, --block-every)")


@contextmanager
def convergence_notes(verb: str) -> Iterator[None]:
    """Print the :class:`SamplerConvergenceWarning` raised inside as stderr lines
    ``romap VERB: warning: ...`` (the CLI's form): one per unit up to
    :data:`MAX_CONVERGENCE_LINES`, else one line for all (:func:`convergence_summary`); other
    warnings are shown as usual."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", SamplerConvergenceWarning)
        yield
    notes = [w.message for w in caught if issubclass(w.category, SamplerConvergenceWarning)]
    for w in caught:
        if not issubclass(w.category, SamplerConvergenceWarning):
            warnings.warn_explicit(w.message, w.category, w.filename, w.lineno)
    lines = ([str(n) for n in notes] if len(notes) <= MAX_CONVERGENCE_LINES
             else [convergence_summary(notes)])
    for line in lines:
        print(f"romap {verb}: warning: {line}", file=sys.stderr)
