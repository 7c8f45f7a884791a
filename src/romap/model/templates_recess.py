"""The recess-shape template: a door's signature is a flat segment behind the wall line.

The paper scores a Door by its length, its indentation under a Gaussian fitted on shallow
recesses and its neighbours' labels, so a door in a deep recess pays for its depth and for the
recess sides next to it (the Door-Other neighbour weight). :class:`Recess` (``recess``) sees
the shape instead, from label-independent geometry (:mod:`romap.model.recess`):

* ``recess:l`` = Σ over segments labelled ``l`` of their number of recess ends (0-2): a
  segment joined at its ends, by a jamb or a step, to the wall in front of it;
* ``jamb:FJ`` = number of jamb pairs whose flat segment is labelled ``F`` and whose jamb is
  labelled ``J``: the adjacency of a Door and its jamb gets its own weight, learned apart from
  the Door-Other (or Door-Wall) neighbour weight that every other adjacency pays.

Free weights (indicator counts, not log-likelihoods); nothing fitted. The kernel reads the same
arrays (``layout.RECESS``).
"""

from __future__ import annotations

import numpy as np

from romap.labels import LABEL_CODES, N_LABELS
from romap.model import layout
from romap.model.template import Template, register_template
from romap.model.view import LabelView

#: Feature count: recess ends per label, then jamb pairs per (flat, jamb) label pair.
N_RECESS_FEATURES = N_LABELS + N_LABELS * N_LABELS


@register_template
class Recess(Template):
    """Recess ends per label and jamb-pair label counts (see the module docstring)."""

    name = "recess"
    kernel_slot = layout.RECESS

    def feature_names(self) -> list[str]:
        return ([f"recess:{c}" for c in LABEL_CODES]
                + [f"jamb:{f}{j}" for f in LABEL_CODES for j in LABEL_CODES])

    def full(self, view: LabelView) -> np.ndarray:
        geo, labels = view.inst.recess, view.labels
        out = np.zeros(N_RECESS_FEATURES)
        out[:N_LABELS] = np.bincount(labels, weights=geo.ends, minlength=N_LABELS)
        if len(geo.jambs):
            idx = N_LABELS * labels[geo.jambs[:, 0]] + labels[geo.jambs[:, 1]]
            out[N_LABELS:] = np.bincount(idx, minlength=N_LABELS * N_LABELS)
        return out

    def local(self, view: LabelView, k: int) -> np.ndarray:
        geo, labels = view.inst.recess, view.labels
        out = np.zeros(N_RECESS_FEATURES)
        out[labels[k]] = geo.ends[k]
        sel = (geo.jambs[:, 0] == k) | (geo.jambs[:, 1] == k)
        for flat, jamb in geo.jambs[sel]:
            out[N_LABELS + N_LABELS * labels[flat] + labels[jamb]] += 1.0
        return out


__all__ = ["N_RECESS_FEATURES", "Recess"]
