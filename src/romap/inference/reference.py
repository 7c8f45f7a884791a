"""The plain numpy/python Gibbs sweeps: generic over any templates, slow, the reference.

Systematic scan: each sweep visits the segments in index order and resamples ``y_k`` from
``p(y_k | y_-k)`` computed from the templates' local features (:meth:`RomapModel.
conditional_local`). The uniforms are passed in, so the numba kernel can be checked to draw
exactly the same samples.
"""

from __future__ import annotations

import numpy as np

from romap.inference.draw import draw_label
from romap.model.instance import HallwayInstance
from romap.model.model import RomapModel
from romap.model.view import LabelView


def reference_sweeps(model: RomapModel, inst: HallwayInstance, labels: np.ndarray,
                     uniforms: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Run ``len(uniforms)`` sweeps from ``labels`` (updated in place).

    Args:
        model: weights and fitted templates.
        inst: the hallway.
        labels: (n,) int64 current labels; holds the final labels on return.
        uniforms: (S, n) uniforms in [0, 1), ``uniforms[s, k]`` used for segment k in sweep s.

    Returns:
        (S, n) int8 labels after each sweep and (S, F) feature vectors after each sweep.
    """
    n_sweeps = len(uniforms)
    trace = np.zeros((n_sweeps, inst.n), dtype=np.int8)
    feats = np.zeros((n_sweeps, model.n_features))
    w = model.weights
    view = LabelView.create(inst, labels)
    for s in range(n_sweeps):
        view = LabelView.create(inst, view.labels)  # resynchronise the Wall statistics
        for k in range(inst.n):
            e = model.conditional_local(view, k) @ w
            new = draw_label(float(e[0]), float(e[1]), float(e[2]), float(uniforms[s, k]))
            if new != view.labels[k]:
                view = view.changed(k, new)
        trace[s] = view.labels
        feats[s] = model.features(view)
    labels[:] = view.labels
    return trace, feats
