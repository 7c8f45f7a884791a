"""Templates that read the Wall objects: alignment, door indentation, distance/angle to the
wall, the "no wall" state, and the global variance of door indentations.

"The Wall object" of a segment is always the one of the segment's own Wall-object group (its side
of the hallway, or a run of it, or a room's wall line: :mod:`romap.model.wall_groups`), its
closest Wall object except for segments near the centre line; this keeps every wall-dependent
feature local to a group. Segments in no group, or whose group has no Wall segment, take the
:class:`NoWall` indicator instead of the distance-based features.
"""

from __future__ import annotations

import math

import numpy as np

from romap.labels import Label
from romap.model import layout
from romap.model.submodels import (
    Gaussian,
    Histogram,
    location_scale,
    location_scale_from_dict,
)
from romap.model.submodels import _positive as positive
from romap.model.template import Template, register_template
from romap.model.view import LabelView

WALL, DOOR, OTHER = int(Label.WALL), int(Label.DOOR), int(Label.OTHER)
#: Floors of fitted standard deviations (metres).
MIN_ALIGNMENT_STD = 0.005
MIN_INDENTATION_STD = 0.02
MIN_VARIANCE_STD = 0.01
#: Histogram ranges: signed midpoint distance to the wall (m) and angle to it (rad).
DISTANCE_RANGE = (-2.0, 2.0, 40)
ANGLE_RANGE = (0.0, math.pi / 2, 9)


class SideTemplate(Template):
    """A template summing per-segment terms that read the segment's own group's Wall line.

    Subclasses implement :meth:`terms` for a subset of segments; ``local`` sums them over the
    group of ``k`` (the line, and hence every term of that group, may move when ``y_k`` does).
    """

    wall_dependent = True

    def terms(self, view: LabelView, idx: np.ndarray) -> np.ndarray:
        """(len(idx), n_features) terms of segments ``idx``."""
        raise NotImplementedError

    def full(self, view: LabelView) -> np.ndarray:
        self.check_fitted()
        return self.terms(view, np.arange(view.inst.n)).sum(axis=0)

    def local(self, view: LabelView, k: int) -> np.ndarray:
        return self.terms(view, view.scope(k)).sum(axis=0)


def _true_geometry(views: list[LabelView], label: int) -> tuple[np.ndarray, ...]:
    """Indentation, midpoint distance, angle and msd of true-``label`` segments with a wall."""
    ind, mid, ang, msd = [], [], [], []
    for v in views:
        idx = np.flatnonzero(v.labels == label)
        g = v.geometry(idx)
        ind.append(g.indentation[g.has])
        mid.append(g.mid[g.has])
        ang.append(v.angles(idx)[g.has])
        msd.append(g.msd[g.has])
    return tuple(np.concatenate(x) if x else np.zeros(0) for x in (ind, mid, ang, msd))


@register_template
class WallAlignment(SideTemplate):
    """Wall alignment: for every Wall segment on a side, the Gaussian log-likelihood (zero mean,
    fitted std) of its RMS distance from its Wall line, summed over the Wall segments.

    A sum of per-segment log-likelihoods, not an average: an average would be trivially
    maximised by keeping only one Wall segment per side (distance 0). Each well-aligned Wall
    segment adds about ``-log(std·sqrt(2π))`` > 0, each misaligned one is penalised by
    ``msd / 2std²``. ``msd = (da² + da·db + db²)/3`` is the exact mean squared distance along
    the segment from endpoint distances ``da``, ``db``.
    """

    name = "wall_alignment"
    kernel_slot = layout.ALIGNMENT
    log_likelihood = True
    needs_fit = True

    def __init__(self) -> None:
        super().__init__()
        self.std = 0.03

    def feature_names(self) -> list[str]:
        return ["alignment"]

    def fit(self, views: list[LabelView]) -> None:
        msd = _true_geometry(views, WALL)[3]
        self.std = max(math.sqrt(float(msd.mean())) if len(msd) else 0.03, MIN_ALIGNMENT_STD)
        self.fitted = True

    def terms(self, view: LabelView, idx: np.ndarray) -> np.ndarray:
        g = view.geometry(idx)
        mask = g.has & (view.labels[idx] == WALL)
        const = -math.log(self.std) - 0.5 * math.log(2 * math.pi)
        return np.where(mask, -g.msd / (2 * self.std**2) + const, 0.0)[:, None]

    def get_params(self) -> dict:
        return {"std": self.std}

    def set_params(self, params: dict) -> None:
        self.std = positive(params["std"], f"{self.name} std")
        self.fitted = True


@register_template
class DoorIndentation(SideTemplate):
    """Door indentation: Gaussian log-likelihood of the minimum distance of a Door's endpoints to
    its side's Wall line (the indentation at the hinge). ``nu``: None for the Gaussian, else a
    Student-t's degrees of freedom (:class:`DoorIndentationT`)."""

    name = "door_indentation"
    nu: float | None = None
    kernel_slot = layout.INDENTATION
    log_likelihood = True
    needs_fit = True

    def __init__(self) -> None:
        super().__init__()
        self.model = location_scale(self.nu, np.zeros(0), min_std=MIN_INDENTATION_STD,
                                    default=Gaussian(0.1, 0.1))

    def feature_names(self) -> list[str]:
        return ["indentation"]

    def fit(self, views: list[LabelView]) -> None:
        ind = _true_geometry(views, DOOR)[0]
        self.model = location_scale(self.nu, ind, min_std=MIN_INDENTATION_STD,
                                    default=Gaussian(0.1, 0.1))
        self.fitted = True

    def terms(self, view: LabelView, idx: np.ndarray) -> np.ndarray:
        g = view.geometry(idx)
        mask = g.has & (view.labels[idx] == DOOR)
        return np.where(mask, self.model.logpdf(g.indentation), 0.0)[:, None]

    def get_params(self) -> dict:
        return {"indentation": self.model.to_dict()}

    def set_params(self, params: dict) -> None:
        self.model = location_scale_from_dict(self.nu, params["indentation"])
        self.fitted = True


@register_template
class DoorIndentationT(DoorIndentation):
    """:class:`DoorIndentation` with a Student-t (4 dof, scale = the fitted std): deeply
    recessed doors cost logarithmically, not quadratically."""

    name = "door_indentation_t"
    nu = 4.0


@register_template
class WallRelation(SideTemplate):
    """Distance and angle of a Door or Other relative to its side's Wall object.

    Log-likelihoods under smoothed histograms estimated per label (the paper applies them to
    Others; fitting them for Doors too makes them label-specific, hence discriminative):
    signed midpoint distance (m, outward positive) on ``DISTANCE_RANGE`` and the angle between
    segment and Wall line (rad) on ``ANGLE_RANGE`` (all labels share the bin edges).
    """

    name = "wall_relation"
    kernel_slot = layout.RELATION
    log_likelihood = True
    needs_fit = True
    labels = (DOOR, OTHER)

    def __init__(self) -> None:
        super().__init__()
        lo, hi, n = DISTANCE_RANGE
        alo, ahi, an = ANGLE_RANGE
        self.distance = [Histogram.fit(np.zeros(0), lo=lo, hi=hi, bins=n) for _ in self.labels]
        self.angle = [Histogram.fit(np.zeros(0), lo=alo, hi=ahi, bins=an) for _ in self.labels]

    def feature_names(self) -> list[str]:
        return [f"{kind}:{Label(lab).code}" for lab in self.labels for kind in ("distance",
                                                                                "angle")]

    def fit(self, views: list[LabelView]) -> None:
        lo, hi, n = DISTANCE_RANGE
        alo, ahi, an = ANGLE_RANGE
        self.distance, self.angle = [], []
        for lab in self.labels:
            _, mid, ang, _ = _true_geometry(views, lab)
            self.distance.append(Histogram.fit(mid, lo=lo, hi=hi, bins=n))
            self.angle.append(Histogram.fit(ang, lo=alo, hi=ahi, bins=an))
        self.fitted = True

    def terms(self, view: LabelView, idx: np.ndarray) -> np.ndarray:
        g = view.geometry(idx)
        ang = view.angles(idx)
        out = np.zeros((len(idx), 2 * len(self.labels)))
        for j, lab in enumerate(self.labels):
            mask = g.has & (view.labels[idx] == lab)
            out[:, 2 * j] = np.where(mask, self.distance[j].logpdf(g.mid), 0.0)
            out[:, 2 * j + 1] = np.where(mask, self.angle[j].logpdf(ang), 0.0)
        return out

    def get_params(self) -> dict:
        return {"distance": [h.to_dict() for h in self.distance],
                "angle": [h.to_dict() for h in self.angle]}

    def set_params(self, params: dict) -> None:
        distance = [Histogram.from_dict(d) for d in params["distance"]]
        angle = [Histogram.from_dict(d) for d in params["angle"]]
        for name, hists in (("distance", distance), ("angle", angle)):
            # The numba kernel bins every label's values once, with the first histogram's layout.
            if any((h.lo, h.width) != (hists[0].lo, hists[0].width) for h in hists[1:]):
                msg = f"the {name} histograms of all labels must share 'lo' and 'width'"
                raise ValueError(msg)
        self.distance, self.angle = distance, angle
        self.fitted = True


@register_template
class NoWall(SideTemplate):
    """The defined state of a missing Wall object: counts of Doors and Others that have no Wall
    line to relate to (no group, or no Wall segment in their group)."""

    name = "no_wall"
    kernel_slot = layout.NO_WALL

    def feature_names(self) -> list[str]:
        return ["no_wall:D", "no_wall:O"]

    def terms(self, view: LabelView, idx: np.ndarray) -> np.ndarray:
        has = view.geometry(idx).has
        lab = view.labels[idx]
        return np.stack([(~has & (lab == DOOR)), (~has & (lab == OTHER))], axis=1).astype(float)


@register_template
class IndentationVariance(Template):
    """Global: the spread of the indentations of all Doors of a hallway (with a Wall line),
    as ``-Σ (ind - mean)² / (2 s²)`` with ``s`` the pooled within-hallway std of training
    indentations: a Gaussian log-likelihood around the hallway's own mean (up to constants),
    growing with the number of doors like the other sums."""

    name = "indentation_variance"
    kernel_slot = layout.VARIANCE
    log_likelihood = True
    wall_dependent = True
    needs_fit = True

    def __init__(self) -> None:
        super().__init__()
        self.std = 0.05

    def feature_names(self) -> list[str]:
        return ["indentation_variance"]

    def fit(self, views: list[LabelView]) -> None:
        ss, dof = 0.0, 0
        for v in views:
            ind = _true_geometry([v], DOOR)[0]
            if len(ind) > 1:
                ss += float(((ind - ind.mean()) ** 2).sum())
                dof += len(ind) - 1
        self.std = max(math.sqrt(ss / dof) if dof else 0.05, MIN_VARIANCE_STD)
        self.fitted = True

    def full(self, view: LabelView) -> np.ndarray:
        self.check_fitted()
        g = view.geometry(np.flatnonzero(view.labels == DOOR))
        ind = g.indentation[g.has]
        n = len(ind)
        if n == 0:
            return np.zeros(1)
        s1, s2 = float(ind.sum()), float((ind * ind).sum())
        return np.array([-0.5 * max(0.0, s2 - s1 * s1 / n) / self.std**2])

    def get_params(self) -> dict:
        return {"std": self.std}

    def set_params(self, params: dict) -> None:
        self.std = positive(params["std"], f"{self.name} std")
        self.fitted = True
