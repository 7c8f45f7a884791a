"""The RO-Map model: clique templates, their sub-models and the weight vector.

``p(y | x) ∝ exp(w · f(x, y))`` per hallway, ``f`` the concatenated template features; a map's
distribution is the product over its independent hallways (and the group of loose segments).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from romap.errors import RomapError
from romap.labels import N_LABELS
from romap.model.instance import HallwayInstance, build_instances
from romap.model.template import Template, template_by_name
from romap.model.view import LabelView
from romap.segment_map import SegmentMap

#: The three feature sets of the paper's Table 1, by name.
FEATURE_SETS: dict[str, tuple[str, ...]] = {
    "lengths": ("bias", "length"),
    "lengths+neighbors": ("bias", "length", "neighbors"),
    "all": ("bias", "length", "neighbors", "wall_alignment", "door_indentation",
            "wall_relation", "no_wall", "indentation_variance"),
    # not in the paper: ``all`` with Student-t length and indentation sub-models (see
    # docs/evaluation.md, "Robustness to unseen door types")
    "all_t": ("bias", "length_t", "neighbors", "wall_alignment", "door_indentation_t",
              "wall_relation", "no_wall", "indentation_variance"),
    # not in the paper: ``all`` with relational door rows (per Wall-object group spread of the
    # Doors' indentations and widths) in place of the hallway-wide indentation variance
    # (templates_rows; docs/model.md, "Door rows")
    "rows": ("bias", "length", "neighbors", "wall_alignment", "door_indentation",
             "wall_relation", "no_wall", "door_rows"),
    # not in the paper: ``all`` whose Doors and Others in a Wall-object group without Walls
    # score a uniform baseline for distance and angle instead of nothing (templates_empty;
    # docs/model.md, "Groups without Walls")
    "all_u": ("bias", "length", "neighbors", "wall_alignment", "door_indentation",
              "wall_relation_u", "no_wall", "indentation_variance"),
    # not in the paper: ``all_u`` whose Door length admits double-width doors (a fixed-share
    # single/double mixture; templates_length; docs/model.md, "Double doors")
    "all_ud": ("bias", "length_d", "neighbors", "wall_alignment", "door_indentation",
               "wall_relation_u", "no_wall", "indentation_variance"),
    # not in the paper: ``all_ud`` with the recess shape (recess ends and door-jamb adjacency
    # from label-independent geometry; templates_recess; docs/model.md, "Recess shape")
    "all_udr": ("bias", "length_d", "neighbors", "wall_alignment", "door_indentation",
                "wall_relation_u", "no_wall", "indentation_variance", "recess"),
}


class RomapModel:
    """Templates + weights. ``weights`` defaults to zeros (uniform labels)."""

    def __init__(self, templates: Sequence[Template], weights: np.ndarray | None = None) -> None:
        names = [t.name for t in templates]
        if len(set(names)) != len(names):
            msg = f"duplicate template names in {names}"
            raise RomapError(msg)
        self.templates = list(templates)
        sizes = [t.n_features for t in self.templates]
        bounds = np.concatenate([[0], np.cumsum(sizes)]).astype(int)
        self.slices = {t.name: slice(int(bounds[i]), int(bounds[i + 1]))
                       for i, t in enumerate(self.templates)}
        self.n_features = int(bounds[-1])
        self.weights = np.zeros(self.n_features) if weights is None else np.asarray(
            weights, dtype=float).copy()
        if self.weights.shape != (self.n_features,):
            msg = f"expected {self.n_features} weights, got shape {self.weights.shape}"
            raise RomapError(msg)

    @classmethod
    def from_feature_set(cls, features: str | Sequence[str] = "all") -> RomapModel:
        """A model of the named feature set (``lengths``, ``lengths+neighbors``, ``all``) or of
        an explicit list of registered template names."""
        if isinstance(features, str):
            if features not in FEATURE_SETS:
                msg = f"unknown feature set {features!r}, expected one of {list(FEATURE_SETS)}"
                raise RomapError(msg)
            features = FEATURE_SETS[features]
        return cls([template_by_name(n) for n in features])

    # ----- description ------------------------------------------------------------------
    @property
    def feature_names(self) -> list[str]:
        return [n for t in self.templates for n in t.feature_names()]

    @property
    def wall_dependent(self) -> bool:
        """True when some template reads the Wall objects."""
        return any(t.wall_dependent for t in self.templates)

    @property
    def kernel_supported(self) -> bool:
        """True when every template has a numba kernel implementation."""
        return all(t.kernel_slot is not None for t in self.templates)

    def template(self, name: str) -> Template:
        """The template called ``name``."""
        for t in self.templates:
            if t.name == name:
                return t
        msg = f"model has no template {name!r}"
        raise RomapError(msg)

    def initial_weights(self) -> np.ndarray:
        """1 for log-likelihood features, 0 for indicators: a naive-Bayes-like start."""
        return self.log_likelihood_mask().astype(float)

    def log_likelihood_mask(self) -> np.ndarray:
        """(F,) True for features that are log-likelihoods (weights constrained >= 0)."""
        mask = np.zeros(self.n_features, dtype=bool)
        for t in self.templates:
            mask[self.slices[t.name]] = t.log_likelihood
        return mask

    def weight_bounds(self) -> list[tuple[float | None, float | None]]:
        """L-BFGS-B bounds: ``(0, None)`` for log-likelihood weights, free otherwise."""
        return [(0.0, None) if m else (None, None) for m in self.log_likelihood_mask()]

    # ----- sub-models -------------------------------------------------------------------
    def fit_submodels(self, maps: Sequence[SegmentMap]) -> RomapModel:
        """Estimate every template's generative sub-model from maps with true labels."""
        views = training_views(maps)
        for t in self.templates:
            t.fit(views)
        return self

    # ----- features and energy ----------------------------------------------------------
    def features(self, view: LabelView) -> np.ndarray:
        """Full feature vector ``f(x, y)`` of one hallway."""
        return np.concatenate([t.full(view) for t in self.templates])

    def local(self, view: LabelView, k: int) -> np.ndarray:
        """The part of ``f`` that contains every dependence on ``y_k``."""
        return np.concatenate([t.local(view, k) for t in self.templates])

    def energy(self, view: LabelView) -> float:
        """``w · f(x, y)`` (the unnormalised log-probability)."""
        return float(self.weights @ self.features(view))

    def conditional_local(self, view: LabelView, k: int) -> np.ndarray:
        """(3, F) local feature vectors with ``y_k`` set to W, D, O (others unchanged).

        Rows differ from the full feature vectors by the same vector, so differences, energy
        differences and ``p(y_k | y_-k)`` are exact.
        """
        return np.stack([self.local(view.changed(k, lab), k) for lab in range(N_LABELS)])

    def conditional_features(self, view: LabelView, k: int) -> np.ndarray:
        """(3, F) full feature vectors ``f(x, y_-k ∪ y_k)`` for ``y_k`` = W, D, O."""
        loc = self.conditional_local(view, k)
        rest = self.features(view) - loc[int(view.labels[k])]
        return rest + loc

    def conditional_proba(self, view: LabelView, k: int) -> np.ndarray:
        """(3,) ``p(y_k | y_-k, x, w)``."""
        e = self.conditional_local(view, k) @ self.weights
        p = np.exp(e - e.max())
        return p / p.sum()

    def all_conditional_local(self, view: LabelView) -> np.ndarray:
        """(n, 3, F) :meth:`conditional_local` for every segment (for pseudo-likelihood)."""
        n = view.inst.n
        out = np.zeros((n, N_LABELS, self.n_features))
        for k in range(n):
            out[k] = self.conditional_local(view, k)
        return out

    def map_features(self, seg_map: SegmentMap, labels: np.ndarray | None = None) -> np.ndarray:
        """Feature vector of a whole map (sum over hallways); true labels by default."""
        labels = _labels_or_truth(seg_map, labels)
        return sum((self.features(LabelView.create(inst, labels[inst.index]))
                    for inst in build_instances(seg_map)), np.zeros(self.n_features))

    # ----- persistence ------------------------------------------------------------------
    def to_dict(self) -> dict:
        """JSON-able description: template names with fitted parameters, and the weights."""
        return {
            "templates": [{"name": t.name, "params": t.get_params()} for t in self.templates],
            "feature_names": self.feature_names,
            "weights": [float(v) for v in self.weights],
        }

    @classmethod
    def from_dict(cls, data: dict) -> RomapModel:
        """Inverse of :meth:`to_dict` (templates looked up by registered name)."""
        templates = []
        for entry in data["templates"]:
            t = template_by_name(str(entry["name"]))
            t.set_params(entry["params"])
            templates.append(t)
        return cls(templates, np.asarray(data["weights"], dtype=float))


def _labels_or_truth(seg_map: SegmentMap, labels: np.ndarray | None) -> np.ndarray:
    if labels is None:
        if not seg_map.has_truth:
            msg = f"map {seg_map.source or '<memory>'} has segments without a true label"
            raise RomapError(msg)
        labels = seg_map.true_labels
    return np.asarray(labels, dtype=np.int64)


def training_views(maps: Sequence[SegmentMap]) -> list[LabelView]:
    """One view per hallway of every map, labelled with the true labels."""
    views: list[LabelView] = []
    for seg_map in maps:
        labels = _labels_or_truth(seg_map, None)
        views.extend(LabelView.create(inst, labels[inst.index])
                     for inst in build_instances(seg_map))
    return views


def hallway_views(seg_map: SegmentMap, labels: np.ndarray) -> list[LabelView]:
    """Views of every hallway of ``seg_map`` under a full label vector."""
    labels = np.asarray(labels, dtype=np.int64)
    return [LabelView.create(inst, labels[inst.index]) for inst in build_instances(seg_map)]


__all__ = ["FEATURE_SETS", "HallwayInstance", "RomapModel", "hallway_views", "training_views"]
