"""Tolerances relative to the magnitude of what was summed, for the property tests.

Absolute tolerances fail at random on the hypothesis examples whose sums are large (Doors metres
from their Wall line give indentation terms of ~1e3) or whose Wall line is ill-conditioned (one
short Wall far from the origin). Two sources of difference between an O(1)-updated state and a
recomputation are bounded separately:

* summation rounding: a few ulps of the magnitude of every term that entered the sums;
* the Wall lines: the updated and recomputed statistics give lines that differ by ``Δline``;
  the features move by at most ``Σ |∂f/∂line| |Δline|``, the sensitivity measured by finite
  differences of the features under a perturbed line.
"""

from __future__ import annotations

import numpy as np

from romap.model import LabelView, RomapModel

#: Relative rounding allowance per unit of summed magnitude (about 450 ulps).
REL_ROUNDING = 1e-13
#: Step of the line-sensitivity finite differences (m or unit-normal components).
LINE_STEP = 1e-6


def rounding_tolerance(*magnitudes: np.ndarray) -> np.ndarray:
    """Elementwise allowance for sums whose terms had these absolute magnitudes."""
    total = sum(np.abs(np.asarray(m, dtype=float)) for m in magnitudes)
    return REL_ROUNDING * total + 1e-300


def line_tolerance(model: RomapModel, view: LabelView, full: LabelView) -> np.ndarray:
    """Bound on ``|f(view) - f(full)|`` caused by the two views' different Wall lines."""
    base = model.features(full)
    tol = np.zeros_like(base)
    diff = np.abs(view.lines - full.lines)
    for s, j in zip(*np.nonzero(diff), strict=True):
        lines = full.lines.copy()
        lines[s, j] += LINE_STEP
        moved = LabelView(full.inst, full.labels, full.walls, lines, full.has_wall)
        slope = np.abs(model.features(moved) - base) / LINE_STEP
        tol += 4.0 * slope * diff[s, j]
    return tol


def assert_features_close(got: np.ndarray, want: np.ndarray, tol: np.ndarray,
                          what: str = "features") -> None:
    """``|got - want| <= tol`` elementwise, with a message naming the worst feature."""
    err = np.abs(np.asarray(got) - np.asarray(want))
    bad = err > tol
    if np.any(bad):
        i = int(np.argmax(err - tol))
        msg = (f"{what}: {int(bad.sum())} entries off, worst [{i}] got {got[i]!r} want "
               f"{want[i]!r} (|diff| {err[i]:.3g} > tolerance {tol[i]:.3g})")
        raise AssertionError(msg)
