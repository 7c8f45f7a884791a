"""MCMC maximum likelihood of the weights of a log-linear model (paper section 3.2).

The objective over training maps ``j`` with true labels ``y_j`` and ``t_j = f(x_j, y_j)`` is

    L(w) = sum_j [ -w·t_j + log Z_j(w) ] + |w|^2 / (2 sigma^2),

with gradient ``sum_j (E_w[f | x_j] - t_j) + w / sigma^2``. ``log Z`` and ``E_w[f]`` are
intractable; Gibbs chains on every training map give feature samples at a reference weight
``w_r``. Around ``w_r`` the samples are reused by importance reweighting (Geyer and Thompson):
with ``d = w - w_r`` and the stored differences ``D_js = f_js - t_j`` (as in the paper),

    -w·t_j + log Z_j(w) = const_j + log mean_s exp(d·D_js),

a smooth convex surrogate of ``L`` (up to a constant) whose gradient is the reweighted mean of
``D``. Each round minimises the surrogate with L-BFGS-B inside a box trust region around ``w_r``,
then backs off along the step until the effective sample size (ESS) of every map's importance
weights is at least ``min_ess`` of its samples, and resamples there with persistent chains
(continued from their last states, so the short ``burn_in`` of later rounds suffices).

The trust region is a box of ``max_step`` in weight units. A scale-free box (``max_step / s_k``
with ``s_k`` the sampled std of feature ``k``) was tried and rejected: log-likelihood features
have heavy tails under poor weights (a Door many metres from a Wall line fitted to a
perpendicular segment gives a huge negative log-likelihood), so ``s_k`` is dominated by exactly
the states learning must move away from, and the weights froze. The ESS back-off is what keeps
each step inside the region where the reweighted samples are trustworthy.

Model-agnostic: anything that samples feature vectors of a training map at given weights fits
(:class:`ChainSampler`); :mod:`romap.learning.ro_map_sampler` adapts the RO-Map model.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Protocol

import numpy as np


class ChainSampler(Protocol):
    """Runs Gibbs chains on training map ``j`` at ``weights``.

    Returns ``(samples, state)``: samples are the (S, K) feature vectors of the kept sweeps of
    all chains; ``state`` is opaque and is passed back next round to continue the chains
    (``None`` on the first call: random initialisation).
    """

    def __call__(self, j: int, weights: np.ndarray, state: object | None, *, burn_in: int,
                 n_samples: int, seed: int) -> tuple[np.ndarray, object]: ...


@dataclass(frozen=True)
class MCMCSettings:
    """Settings of :func:`fit_mcmc`, fixed beforehand (never tuned on test environments).

    Attributes:
        sigma: standard deviation of the Gaussian prior on every weight.
        max_rounds: sampling rounds (each one Gibbs run per training map).
        first_burn_in: sweeps discarded in round 0 (chains start from random labels).
        burn_in: sweeps discarded in later rounds (persistent chains, small weight change).
        n_samples: kept sweeps per chain and round.
        min_ess: smallest accepted effective-sample-size fraction of the importance weights.
        max_step: half side of the box trust region of one round (weight units).
        tol: stop when a round's full (not backed-off) step is below ``tol`` in every weight.
        average_from: return the mean of the iterates after this fraction of the rounds run
            (Polyak-Ruppert averaging, damps the Monte Carlo noise of the last steps);
            1.0 returns the last iterate.
    """

    sigma: float = 1.0
    max_rounds: int = 12
    first_burn_in: int = 50
    burn_in: int = 10
    n_samples: int = 50
    min_ess: float = 0.5
    max_step: float = 0.5
    tol: float = 0.01
    average_from: float = 1.0


@dataclass
class MCMCResult:
    """Fitted weights, the iterates (start first) and a per-round trace (surrogate decrease,
    step, back-off, ESS, gradient norm at the round's start)."""

    weights: np.ndarray
    rounds: int
    converged: bool
    history: list[dict[str, float]] = field(default_factory=list)
    iterates: np.ndarray | None = None


def logsumexp(x: np.ndarray) -> float:
    """``log(sum(exp(x)))`` of a 1-D array, stable (scipy's version costs ~100 us a call in
    array-API dispatch, which dominated learning time)."""
    top = float(np.max(x))
    return top + float(np.log(np.sum(np.exp(x - top))))


def surrogate(w: np.ndarray, w_ref: np.ndarray, diffs: Sequence[np.ndarray], sigma: float
              ) -> tuple[float, np.ndarray]:
    """Importance-sampling estimate of ``L(w)`` up to a constant, and its gradient.

    ``diffs[j]`` is the (S_j, K) array of ``f - t_j`` sampled on map ``j`` at ``w_ref``.
    """
    d = np.asarray(w, float) - w_ref
    value = float(w @ w) / (2.0 * sigma**2)
    grad = np.asarray(w, float) / sigma**2
    for x in diffs:
        logits = x @ d
        lse = logsumexp(logits)
        value += lse - np.log(len(x))
        grad = grad + np.exp(logits - lse) @ x
    return value, grad


def ess_fraction(w: np.ndarray, w_ref: np.ndarray, diffs: Sequence[np.ndarray]) -> float:
    """Smallest over maps of ESS / S of the importance weights ``exp((w - w_ref)·D)``."""
    d = np.asarray(w, float) - w_ref
    worst = 1.0
    for x in diffs:
        logits = x @ d
        pi = np.exp(logits - logsumexp(logits))
        worst = min(worst, 1.0 / float(np.sum(pi * pi)) / len(x))
    return worst


def _step(w_ref: np.ndarray, diffs: Sequence[np.ndarray], settings: MCMCSettings,
          lower: np.ndarray) -> tuple[np.ndarray, float, float]:
    """Minimise the surrogate in the trust box, then back off until the ESS is acceptable.

    Returns the new weights, their ESS fraction and the back-off factor (1 = full step).
    """
    bounds = [(max(v - settings.max_step, lo), v + settings.max_step)
              for v, lo in zip(w_ref, lower, strict=True)]
    from scipy.optimize import minimize  # noqa: PLC0415  (slow to import; only for fitting)

    res = minimize(surrogate, w_ref, args=(w_ref, diffs, settings.sigma), jac=True,
                   method="L-BFGS-B", bounds=bounds, options={"maxiter": 200})
    target = np.asarray(res.x, float)
    ess = ess_fraction(target, w_ref, diffs)
    shrink = 1.0
    while ess < settings.min_ess and shrink > 1e-3:
        shrink *= 0.5
        ess = ess_fraction(w_ref + shrink * (target - w_ref), w_ref, diffs)
    return w_ref + shrink * (target - w_ref), ess, shrink


def fit_mcmc(true_features: Sequence[np.ndarray], sampler: ChainSampler, w0: np.ndarray,
             settings: MCMCSettings | None = None, *, seed: int = 0,
             lower: np.ndarray | None = None,
             on_round: Callable[[int, dict[str, float]], None] | None = None) -> MCMCResult:
    """Minimise ``L(w)`` from ``w0`` (e.g. the pseudo-likelihood weights).

    Args:
        true_features: ``t_j = f(x_j, y_j)`` of every training map, each (K,).
        sampler: draws feature samples of map ``j`` at given weights (:class:`ChainSampler`).
        w0: starting weights (K,).
        settings: see :class:`MCMCSettings`.
        seed: base seed; round ``r`` on map ``j`` uses a seed derived from ``(seed, r, j)``.
        lower: optional (K,) lower bounds of the weights (``-inf`` for none), e.g. 0 for
            log-likelihood features; ``w0`` is clipped to them.
        on_round: called after every round with its trace entry (e.g. a progress bar).
    """
    settings = settings or MCMCSettings()
    truths = [np.asarray(t, float) for t in true_features]
    lower = np.full(len(w0), -np.inf) if lower is None else np.asarray(lower, float)
    w = np.maximum(np.asarray(w0, float), lower)
    states: list[object | None] = [None] * len(truths)
    history: list[dict[str, float]] = []
    converged = False
    rounds = 0
    iterates = [w.copy()]
    for rounds in range(1, settings.max_rounds + 1):
        burn = settings.first_burn_in if rounds == 1 else settings.burn_in
        diffs = []
        for j, t in enumerate(truths):
            run_seed = int(np.random.SeedSequence([seed, rounds, j]).generate_state(1)[0])
            samples, states[j] = sampler(j, w, states[j], burn_in=burn,
                                         n_samples=settings.n_samples, seed=run_seed)
            diffs.append(np.asarray(samples, float) - t)
        start_value, start_grad = surrogate(w, w, diffs, settings.sigma)
        new_w, ess, shrink = _step(w, diffs, settings, lower)
        step = float(np.max(np.abs(new_w - w))) if len(w) else 0.0
        entry = {"round": float(rounds), "step": step, "backoff": shrink, "ess": ess,
                 "grad_norm": float(np.linalg.norm(start_grad)),
                 "decrease": float(start_value - surrogate(new_w, w, diffs, settings.sigma)[0])}
        history.append(entry)
        if on_round is not None:
            on_round(rounds, entry)
        w = new_w
        iterates.append(w.copy())
        if step < settings.tol and shrink == 1.0:
            converged = True
            break
    first = min(int(settings.average_from * rounds) + 1, rounds)
    final = np.mean(iterates[first:], axis=0) if settings.average_from < 1.0 else w
    return MCMCResult(np.asarray(final, float), rounds, converged, history, np.asarray(iterates))
