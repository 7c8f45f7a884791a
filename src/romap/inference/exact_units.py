"""Exact labelling of a small unit: marginals and the most probable labelling by enumeration.

A unit of ``n`` segments whose ``3^n`` labellings fit :data:`DEFAULT_EXACT_STATES` is not
sampled: every labelling's energy ``w · f`` (Wall objects included) is computed
(:mod:`.kernel_enumerate` in numba, :func:`.exact.enumerate_features` for custom templates) and
``p(y | x) = exp(w · f(y)) / Z`` summed per segment. The result is deterministic and does not
depend on the seed; the final labels are each segment's most probable label (``counts``, the
marginal mode: ties W < D < O, as the sampler) or the labelling of highest energy (``best``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from romap.labels import N_LABELS
from romap.model.instance import HallwayInstance
from romap.model.model import RomapModel

#: Largest number of labellings enumerated per unit by default: 3^9 = 19,683 (n <= 9), about
#: 0.1 s in numba on one core; 3^10 costs about 0.25 s, more than sampling such a unit.
DEFAULT_EXACT_STATES = 3**9


@dataclass(frozen=True)
class ExactUnit:
    """Exact results of one unit: (n, 3) marginals, the most probable labelling, log Z."""

    marginals: np.ndarray
    best_labels: np.ndarray
    log_z: float


def is_exact(n: int, max_states: int) -> bool:
    """Whether a unit of ``n`` segments is enumerated under a budget of ``max_states``."""
    return n >= 1 and N_LABELS**n <= max_states


def marginals_from_energies(energies: np.ndarray, n: int) -> tuple[np.ndarray, float]:
    """(n, 3) marginals and log Z from the (3^n,) energies in lexicographic order."""
    top = float(np.max(energies))
    log_z = top + float(np.log(np.sum(np.exp(energies - top))))
    p = np.exp(energies - log_z).reshape((N_LABELS,) * n)
    marg = np.empty((n, N_LABELS))
    for k in range(n):
        marg[k] = p.sum(axis=tuple(j for j in range(n) if j != k))
    return marg, log_z


def unit_energies(model: RomapModel, inst: HallwayInstance) -> np.ndarray:
    """(3^n,) energies of every labelling of ``inst``, numba when the model has kernels."""
    if model.kernel_supported:
        from romap.inference.kernel_enumerate import kernel_energies  # noqa: PLC0415 (numba)

        return kernel_energies(model, inst)
    from romap.inference.exact import enumerate_features  # noqa: PLC0415

    _, feats = enumerate_features(model, inst)
    return feats @ model.weights


def exact_unit(model: RomapModel, inst: HallwayInstance) -> ExactUnit:
    """Exact marginals, most probable labelling and log Z of one unit."""
    energies = unit_energies(model, inst)
    marg, log_z = marginals_from_energies(energies, inst.n)
    code = int(np.argmax(energies))  # the first of equal maxima: lexicographically smallest
    digits = np.array(np.unravel_index(code, (N_LABELS,) * inst.n), dtype=np.int8)
    return ExactUnit(marginals=marg, best_labels=digits.reshape(inst.n), log_z=log_z)


__all__ = ["DEFAULT_EXACT_STATES", "ExactUnit", "exact_unit", "is_exact",
           "marginals_from_energies", "unit_energies"]
