"""Initial labels of Gibbs chains: uniformly random, or a local classifier's guess.

The local classifier is the model's own label-local part: the templates whose features of
segment ``k`` depend on ``y_k`` alone (:data:`LOCAL_TEMPLATES`: the label bias and the length
sub-models). Each segment starts at ``argmax_l w · f_local(y_k = l)``, ignoring neighbours and
Wall objects: a cheap, deterministic guess (long segments Wall, door-sized ones Door) from which
the relational terms then only have to repair the exceptions.
"""

from __future__ import annotations

import numpy as np

from romap.errors import RomapError
from romap.labels import N_LABELS
from romap.model.instance import HallwayInstance
from romap.model.model import RomapModel
from romap.model.view import LabelView

#: Templates whose local features depend on the segment's own label only.
LOCAL_TEMPLATES = ("bias", "length", "length_t")
#: Accepted values of ``start``: every chain random, every chain local, or alternating
#: (even chains random, odd chains local: overdispersed starts for the convergence check).
STARTS = ("random", "local", "mixed")


def check_start(start: str) -> None:
    """Raise :class:`RomapError` for an unknown ``start``."""
    if start not in STARTS:
        msg = f"unknown start {start!r}, expected one of {', '.join(STARTS)}"
        raise RomapError(msg)


def local_scores(model: RomapModel, inst: HallwayInstance) -> np.ndarray:
    """(n, 3) ``w · f_local(y_k = l)`` of the label-local templates."""
    local = [t for t in model.templates if t.name in LOCAL_TEMPLATES]
    scores = np.zeros((inst.n, N_LABELS))
    for lab in range(N_LABELS):
        view = LabelView.create(inst, np.full(inst.n, lab, dtype=np.int64))
        for t in local:
            w = model.weights[model.slices[t.name]]
            for k in range(inst.n):
                scores[k, lab] += t.local(view, k) @ w
    return scores


def local_start(model: RomapModel, inst: HallwayInstance) -> np.ndarray:
    """(n,) int64 labels of the local classifier (ties to the lower label)."""
    return np.argmax(local_scores(model, inst), axis=1).astype(np.int64)


def uses_local(start: str, chain: int) -> bool:
    """Whether chain ``chain`` starts from the local classifier under ``start``."""
    return start == "local" or (start == "mixed" and chain % 2 == 1)
