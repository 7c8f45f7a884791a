"""Label a map unit by unit with results that do not depend on the seed where it can be helped.

Each labelling unit (a hallway, a room's or hall's view: one :class:`HallwayInstance`) is

* **exact** when its ``3^n`` labellings fit ``exact_states`` (:mod:`.exact_units`):
  deterministic marginals and labels, no sampling at all;
* otherwise **sampled** until the :class:`~.adaptive.StoppingRule` holds or its cap is reached
  (:mod:`.adaptive`), reported as converged or not.

:func:`label_map` returns the labels, marginals and a :class:`UnitReport` per unit; the
labeller turns unconverged units into :class:`~.convergence.SamplerConvergenceWarning` lines.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from romap.errors import RomapError
from romap.inference.adaptive import StoppingRule, sample_unit
from romap.inference.exact_units import exact_unit, is_exact
from romap.inference.gibbs import DECISIONS, resolve_backend
from romap.labels import N_LABELS
from romap.model.instance import build_instances
from romap.model.model import RomapModel
from romap.segment_map import INFERENCE_METHODS, NO_INFERENCE, SegmentMap

#: How a unit's labels were found, as map.json's ``inference`` field names it.
EXACT, SAMPLED, UNCONVERGED = INFERENCE_METHODS


@dataclass(frozen=True)
class UnitReport:
    """How one unit was labelled: its segments' positions, the method, sweeps per chain (0 when
    exact), the largest R-hat and Monte Carlo error of its marginals (0 when exact)."""

    index: np.ndarray
    method: str
    sweeps: int = 0
    max_rhat: float = 1.0
    max_mcse: float = 0.0


@dataclass
class MapLabelling:
    """Labels (N,), marginals (N, 3), one report per unit."""

    labels: np.ndarray
    marginals: np.ndarray
    units: list[UnitReport] = field(default_factory=list)

    def methods(self) -> np.ndarray:
        """(N,) int8: each segment's unit method as an index into
        :data:`~romap.segment_map.INFERENCE_METHODS` (``NO_INFERENCE`` outside every unit)."""
        out = np.full(len(self.labels), NO_INFERENCE, dtype=np.int8)
        for u in self.units:
            out[u.index] = INFERENCE_METHODS.index(u.method)
        return out


def label_map(model: RomapModel, seg_map: SegmentMap, *, exact_states: int,
              rule: StoppingRule, n_chains: int = 4, n_sweeps: int = 1000, burn_in: int = 200,
              seed: int = 0, backend: str = "auto", start: str = "random", anneal: int = 0,
              n_temps: int = 1, min_beta: float = 0.3, swap_every: int = 10,
              block_every: int = 0, decision: str = "counts",
              block_moves: str = "all") -> MapLabelling:
    """Label every unit of ``seg_map`` exactly or by sampling to convergence (module docs).

    ``decision``: ``counts`` (each segment's most probable label) or ``best`` (the labelling
    of highest energy: exact for enumerated units, the best kept state otherwise).
    """
    if decision not in DECISIONS:
        msg = f"unknown decision {decision!r}, expected one of {', '.join(DECISIONS)}"
        raise RomapError(msg)
    backend = resolve_backend(model, backend)
    for t in model.templates:
        t.check_fitted()
    n = len(seg_map)
    labels = np.zeros(n, dtype=np.int8)
    marginals = np.zeros((n, N_LABELS))
    reports = []
    for h, inst in enumerate(build_instances(seg_map)):
        if is_exact(inst.n, exact_states):
            ex = exact_unit(model, inst)
            marg, best = ex.marginals, ex.best_labels
            reports.append(UnitReport(inst.index, EXACT))
        else:
            s = sample_unit(model, inst, h, rule, n_chains=n_chains, n_sweeps=n_sweeps,
                            burn_in=burn_in, seed=seed, backend=backend, start=start,
                            anneal=anneal, n_temps=n_temps, min_beta=min_beta,
                            swap_every=swap_every, block_every=block_every,
                            block_moves=block_moves)
            marg, best = s.marginals, s.best_labels
            reports.append(UnitReport(inst.index, SAMPLED if s.converged else UNCONVERGED,
                                      s.sweeps, float(np.max(s.rhat)), float(np.max(s.mcse))))
        marginals[inst.index] = marg
        labels[inst.index] = np.argmax(marg, axis=1) if decision == "counts" else best
    return MapLabelling(labels=labels, marginals=marginals, units=reports)


def unconverged_message(report: UnitReport, rule: StoppingRule, where: str = "") -> str:
    """One line for a unit that hit the cap (the CLI prints it as a warning)."""
    prefix = f"{where}: " if where else ""
    if math.isinf(rule.max_mcse):  # no convergence sampling asked for: the plain R-hat check
        return (f"{prefix}Gibbs chains disagree after {rule.max_sweeps} sweeps per chain "
                f"(largest R-hat {report.max_rhat:.3g}, limit {rule.max_rhat}); its labels and "
                "marginals may depend on the seed: add chains or block moves (--chains, "
                "--block-every), or sample until converged (--max-mcse)")
    return (f"{prefix}sampling stopped at its cap of {rule.max_sweeps} sweeps per chain before "
            f"its marginals converged (largest R-hat {report.max_rhat:.3g}, limit "
            f"{rule.max_rhat}; largest Monte Carlo error {report.max_mcse:.3g}, limit "
            f"{rule.max_mcse}); its labels and marginals may depend on the seed: add chains or "
            "block moves (--chains, --block-every)")


__all__ = ["EXACT", "SAMPLED", "UNCONVERGED", "MapLabelling", "UnitReport", "label_map",
           "unconverged_message"]
