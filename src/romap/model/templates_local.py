"""Templates that do not read the Wall objects: label bias, segment length, neighbourhood."""

from __future__ import annotations

import numpy as np

from romap.labels import LABEL_CODES, N_LABELS
from romap.model import layout
from romap.model.submodels import Gaussian, location_scale, location_scale_from_dict
from romap.model.template import Template, register_template
from romap.model.view import LabelView

#: Smallest standard deviation of a fitted log-length Gaussian (natural-log units).
MIN_LOG_LENGTH_STD = 0.05


@register_template
class LabelBias(Template):
    """One indicator per label (counts of W, D, O): the labels' prior log-odds.

    Not in the paper's feature list; included in every feature set because without it the
    log-likelihood features would have to carry the class priors.
    """

    name = "bias"
    kernel_slot = layout.BIAS

    def feature_names(self) -> list[str]:
        return [f"bias:{c}" for c in LABEL_CODES]

    def full(self, view: LabelView) -> np.ndarray:
        return np.bincount(view.labels, minlength=N_LABELS).astype(float)

    def local(self, view: LabelView, k: int) -> np.ndarray:
        out = np.zeros(N_LABELS)
        out[view.labels[k]] = 1.0
        return out


@register_template
class SegmentLength(Template):
    """Local feature: log-likelihood of the segment length under a Gaussian per label.

    The Gaussian is on the natural log of the length in metres (lengths are positive and
    right-skewed, so log-length is close to normal; the log-Jacobian is ignored). Feature ``l``
    sums the log density over the segments labelled ``l``. ``nu`` (class attribute): None for
    the Gaussian, else the degrees of freedom of a Student-t (see :class:`SegmentLengthT`).
    """

    name = "length"
    nu: float | None = None
    kernel_slot = layout.LENGTH
    log_likelihood = True
    needs_fit = True

    def __init__(self) -> None:
        super().__init__()
        self.models = [location_scale(self.nu, np.zeros(0), min_std=MIN_LOG_LENGTH_STD,
                                      default=Gaussian()) for _ in range(N_LABELS)]

    def feature_names(self) -> list[str]:
        return [f"length:{c}" for c in LABEL_CODES]

    def fit(self, views: list[LabelView]) -> None:
        logs = np.concatenate([v.inst.log_lengths for v in views])
        labels = np.concatenate([v.labels for v in views])
        overall = Gaussian.fit(logs, min_std=MIN_LOG_LENGTH_STD)
        self.models = [location_scale(self.nu, logs[labels == lab], min_std=MIN_LOG_LENGTH_STD,
                                      default=overall) for lab in range(N_LABELS)]
        self.fitted = True

    def table(self, view: LabelView) -> np.ndarray:
        """(n, 3) log density of each segment's length under each label's Gaussian."""
        return np.stack([m.logpdf(view.inst.log_lengths) for m in self.models], axis=1)

    def full(self, view: LabelView) -> np.ndarray:
        self.check_fitted()
        table = self.table(view)
        values = table[np.arange(view.inst.n), view.labels]
        return np.bincount(view.labels, weights=values, minlength=N_LABELS)

    def local(self, view: LabelView, k: int) -> np.ndarray:
        out = np.zeros(N_LABELS)
        lab = view.labels[k]
        out[lab] = self.models[lab].logpdf(view.inst.log_lengths[k])
        return out

    def get_params(self) -> dict:
        return {"log_length": [m.to_dict() for m in self.models]}

    def set_params(self, params: dict) -> None:
        self.models = [location_scale_from_dict(self.nu, d) for d in params["log_length"]]
        self.fitted = True


@register_template
class SegmentLengthT(SegmentLength):
    """:class:`SegmentLength` with a Student-t (4 dof, scale = the fitted std) per label instead
    of the Gaussian: lengths far outside the training range (double doors) cost
    logarithmically, not quadratically. Same kernel slot (the kernel reads the table)."""

    name = "length_t"
    nu = 4.0


@register_template
class Neighbours(Template):
    """Neighbourhood: one indicator per unordered label pair of segments whose endpoints lie
    within :data:`~romap.model.instance.NEIGHBOUR_RADIUS` (0.4 m) of each other."""

    name = "neighbors"
    kernel_slot = layout.PAIRS

    def feature_names(self) -> list[str]:
        return [f"pair:{p}" for p in layout.PAIR_NAMES]

    def full(self, view: LabelView) -> np.ndarray:
        pairs = view.inst.pairs
        idx = layout.PAIR_INDEX[view.labels[pairs[:, 0]], view.labels[pairs[:, 1]]]
        return np.bincount(idx, minlength=len(layout.PAIR_NAMES)).astype(float)

    def local(self, view: LabelView, k: int) -> np.ndarray:
        nbrs = view.inst.neighbours(k)
        idx = layout.PAIR_INDEX[view.labels[k], view.labels[nbrs]]
        return np.bincount(idx, minlength=len(layout.PAIR_NAMES)).astype(float)
