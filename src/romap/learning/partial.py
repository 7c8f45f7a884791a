"""Learning from partially labelled maps: impute the unknown labels, refit, repeat (hard EM).

A user who corrects a few segments of their own building has a map where only some segments
carry a true label. :func:`fit_partial` learns from such maps, alone or together with fully
labelled ones:

1. **Start**: a fitted model (``start``, e.g. the shipped default), else one fitted on the fully
   labelled maps given. Without either there is nothing to impute with: an error.
2. **E-step (imputation)**: every unknown label of a partial map gets the model's most probable
   value *given the known labels*: the unclamped Gibbs labelling as a start, then iterated
   conditional modes (each unknown segment set to the argmax of ``p(y_k | y_-k)``, the known
   segments held at their true labels) until no label changes. Deterministic for a seed.
3. **M-step**: the sub-models are re-estimated on the fully labelled maps plus the completed
   partial maps (so a wide door the user labelled widens the Door length model); the weights
   maximise the pseudo-likelihood of every segment of the full maps and of the *known* segments
   of the partial maps only (their neighbours and Wall objects follow the imputed labels); an
   imputed label never acts as evidence for its own conditional.
4. Repeat from 2 until the imputation no longer changes or ``rounds`` is reached.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace

import numpy as np

from romap.errors import RomapError
from romap.inference.gibbs import gibbs
from romap.learning.pseudo_likelihood import (
    DEFAULT_SIGMA,
    PseudoLikelihoodData,
    minimize_pseudo_likelihood,
)
from romap.model.instance import build_instances
from romap.model.model import RomapModel
from romap.model.view import LabelView
from romap.segment_map import SegmentMap

#: Imputation / refit rounds at most (fixed beforehand, not tuned: each round costs one
#: pseudo-likelihood fit).
DEFAULT_ROUNDS = 2
#: Iterated-conditional-modes sweeps at most per imputation.
MAX_ICM_SWEEPS = 20
#: Gibbs settings of the unclamped starting labelling of an imputation.
_START_GIBBS = {"n_chains": 2, "n_sweeps": 300, "burn_in": 100}


def is_partial(seg_map: SegmentMap) -> bool:
    """True when some segment of the map has no true label."""
    return bool(np.any(seg_map.true_labels < 0))


def impute_labels(model: RomapModel, seg_map: SegmentMap, *, seed: int = 0,
                  backend: str = "auto") -> np.ndarray:
    """(N,) labels: the true label where known, the model's conditional mode elsewhere."""
    known = seg_map.true_labels >= 0
    start = gibbs(model, seg_map, seed=seed, backend=backend, **_START_GIBBS).labels
    labels = np.where(known, seg_map.true_labels, start).astype(np.int64)
    for inst in build_instances(seg_map):
        free = np.flatnonzero(~known[inst.index])
        view = LabelView.create(inst, labels[inst.index])
        for _ in range(MAX_ICM_SWEEPS):
            changed = False
            for k in free:
                best = int(np.argmax(model.conditional_proba(view, int(k))))
                if best != int(view.labels[k]):
                    view = view.changed(int(k), best)
                    changed = True
            if not changed:
                break
        labels[inst.index] = view.labels
    return labels


def known_rows(model: RomapModel, completed: Sequence[SegmentMap],
               known: Sequence[np.ndarray]) -> PseudoLikelihoodData:
    """Conditional local features ``(K, 3, F)`` and labels of the ``known`` segments of the
    ``completed`` maps, the other labels (neighbours, Wall objects) at their imputed values."""
    blocks, truth = [np.zeros((0, 3, model.n_features))], [np.zeros(0, dtype=np.int64)]
    for seg_map, mask in zip(completed, known, strict=True):
        labels = np.asarray(seg_map.true_labels, dtype=np.int64)
        for inst in build_instances(seg_map):
            rows = np.flatnonzero(np.asarray(mask, dtype=bool)[inst.index])
            if not len(rows):
                continue
            view = LabelView.create(inst, labels[inst.index])
            blocks.append(np.stack([model.conditional_local(view, int(k)) for k in rows]))
            truth.append(view.labels[rows])
    return PseudoLikelihoodData(np.concatenate(blocks), np.concatenate(truth))


def fit_weights(model: RomapModel, full: Sequence[SegmentMap], completed: Sequence[SegmentMap],
                known: Sequence[np.ndarray], *, sigma: float = DEFAULT_SIGMA,
                w0: np.ndarray | None = None) -> np.ndarray:
    """Pseudo-likelihood weights over all segments of ``full`` and the ``known`` segments of
    ``completed`` (partial maps whose unknown labels were imputed)."""
    every = PseudoLikelihoodData.from_maps(model, full)
    some = known_rows(model, completed, known)
    data = PseudoLikelihoodData(np.concatenate([every.local, some.local]),
                                np.concatenate([every.truth, some.truth]))
    return minimize_pseudo_likelihood(model, data, sigma=sigma, w0=w0)


def fit_partial(features: str | Sequence[str], maps: Sequence[SegmentMap], *,
                sigma: float = DEFAULT_SIGMA, start: RomapModel | None = None,
                rounds: int = DEFAULT_ROUNDS, seed: int = 0, backend: str = "auto"
                ) -> RomapModel:
    """A model fitted on fully and partially labelled ``maps`` (see the module docstring).

    ``features`` names the templates of a fresh model; with ``start`` its templates are used.
    """
    full = [m for m in maps if not is_partial(m)]
    partial = [m for m in maps if is_partial(m)]
    for m in partial:
        if not np.any(m.true_labels >= 0):
            msg = f"map {m.source or '<memory>'} has no segment with a true label"
            raise RomapError(msg)
    if start is None and not full:
        where = partial[0].source or "<memory>"
        msg = (f"map {where} has segments without a true label, and learning from partial "
               "labels needs a starting model: give fully labelled maps too, or a fitted model "
               "(romap train --from-model default)")
        raise RomapError(msg)
    names = [t.name for t in start.templates] if start is not None else features
    model = start
    if model is None:
        model = RomapModel.from_feature_set(names).fit_submodels(full)
        model.weights = fit_weights(model, full, [], [], sigma=sigma)
    previous: list[np.ndarray] | None = None
    for r in range(max(rounds, 1)):
        imputed = [impute_labels(model, m, seed=seed + r, backend=backend) for m in partial]
        if previous is not None and all(np.array_equal(a, b) for a, b in
                                        zip(imputed, previous, strict=True)):
            break
        previous = imputed
        completed = [replace(m, true_labels=lab.astype(np.int8))
                     for m, lab in zip(partial, imputed, strict=True)]
        fresh = RomapModel.from_feature_set(names).fit_submodels([*full, *completed])
        fresh.weights = fit_weights(fresh, full, completed,
                                    [m.true_labels >= 0 for m in partial], sigma=sigma,
                                    w0=model.weights)
        model = fresh
    return model
