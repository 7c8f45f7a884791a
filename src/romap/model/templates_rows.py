"""Relational door rows: each Door scored against the other Doors of its own Wall-object group.

The paper scores every Door alone against absolute sub-models, so an unusual but consistent row
of doors (double doors, deep recesses) pays once per door. :class:`DoorRows` is an aggregate per
group, built like the Wall object from per-group sufficient statistics of its Doors (count,
Σ x, Σ x², label-dependent, O(1) to update), with two features summed over the groups:

* ``row_indentation``: ``-Σ_g Σ_{Doors in g} (ind - mean_g)² / (2 s_ind²)``, the spread of the
  Doors' indentations around their own row's mean (Doors whose group has a Wall line);
* ``row_width``: the same for the Doors' natural-log lengths around their row's mean, with
  ``s_len``: a row of double doors is as consistent as a row of single ones.

Both are Gaussian log-likelihoods around the row's own mean up to constants (the within-row
variance, per group rather than pooled over the hallway as ``indentation_variance``); ``s`` are
the pooled within-group standard deviations of the training Doors. Feature set ``rows`` uses
this template in place of ``indentation_variance``.
"""

from __future__ import annotations

import math

import numpy as np

from romap.labels import Label
from romap.model import layout
from romap.model.submodels import _positive as positive
from romap.model.template import Template, register_template
from romap.model.view import LabelView

DOOR = int(Label.DOOR)
#: Floors of the fitted within-row standard deviations (metres; natural-log length).
MIN_ROW_INDENTATION_STD = 0.01
MIN_ROW_WIDTH_STD = 0.02


def spread(values: np.ndarray) -> tuple[float, int]:
    """``Σ (x - mean)²`` and its degrees of freedom ``len - 1`` (0, 0 for fewer than 2)."""
    if len(values) < 2:
        return 0.0, 0
    return float(((values - values.mean()) ** 2).sum()), len(values) - 1


def row_term(n: float, s1: float, s2: float, std: float) -> float:
    """``-Σ (x - mean)² / (2 std²)`` from ``(n, Σx, Σx²)``, as the kernel computes it."""
    if n < 0.5:
        return 0.0
    return -0.5 * max(0.0, s2 - s1 * s1 / n) / (std * std)


@register_template
class DoorRows(Template):
    """Per-group spread of Door indentations and Door log-lengths (see the module docstring)."""

    name = "door_rows"
    kernel_slot = layout.DOOR_ROWS
    log_likelihood = True
    wall_dependent = True
    needs_fit = True

    def __init__(self) -> None:
        super().__init__()
        self.indentation_std = 0.05
        self.width_std = 0.1

    def feature_names(self) -> list[str]:
        return ["row_indentation", "row_width"]

    def _rows(self, view: LabelView, groups: np.ndarray) -> list[tuple[np.ndarray, np.ndarray]]:
        """Per group: (indentations of its Doors with a Wall line, log-lengths of its Doors)."""
        out = []
        for g in groups:
            members = view.inst.members(int(g))
            doors = members[view.labels[members] == DOOR]
            geo = view.geometry(doors)
            out.append((geo.indentation[geo.has], view.inst.log_lengths[doors]))
        return out

    def fit(self, views: list[LabelView]) -> None:
        ss = np.zeros(2)
        dof = np.zeros(2)
        for v in views:
            for ind, width in self._rows(v, np.arange(v.inst.n_groups)):
                for j, x in enumerate((ind, width)):
                    s, d = spread(x)
                    ss[j] += s
                    dof[j] += d
        self.indentation_std = max(math.sqrt(ss[0] / dof[0]) if dof[0] else 0.05,
                                   MIN_ROW_INDENTATION_STD)
        self.width_std = max(math.sqrt(ss[1] / dof[1]) if dof[1] else 0.1, MIN_ROW_WIDTH_STD)
        self.fitted = True

    def _sum(self, view: LabelView, groups: np.ndarray) -> np.ndarray:
        out = np.zeros(2)
        for ind, width in self._rows(view, groups):
            for j, (x, std) in enumerate(((ind, self.indentation_std), (width, self.width_std))):
                out[j] += row_term(len(x), float(x.sum()), float((x * x).sum()), std)
        return out

    def full(self, view: LabelView) -> np.ndarray:
        self.check_fitted()
        return self._sum(view, np.arange(view.inst.n_groups))

    def local(self, view: LabelView, k: int) -> np.ndarray:
        g = int(view.inst.group[k])
        return self._sum(view, np.array([g])) if g >= 0 else np.zeros(2)

    def get_params(self) -> dict:
        return {"indentation_std": self.indentation_std, "width_std": self.width_std}

    def set_params(self, params: dict) -> None:
        self.indentation_std = positive(params["indentation_std"], "door_rows indentation_std")
        self.width_std = positive(params["width_std"], "door_rows width_std")
        self.fitted = True
