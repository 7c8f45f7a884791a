"""Label a map unit by unit: every region (or every hallway), each with its own seed.

Split from :mod:`romap.pipeline` so that labelling a segment map (``romap label MAP.map``)
imports none of the log pipeline (scan extraction, fusion, occupancy grids, region finding):
the regions package is imported only for a map that has regions.
"""

from __future__ import annotations

import copy
import sys
from pathlib import Path
from typing import Protocol

import numpy as np

from romap.segment_map import NO_INFERENCE, SegmentMap


class SupportsPredict(Protocol):
    """What labelling needs of a labeller: ``predict(map) -> map with labels (and marginals)``."""

    def predict(self, seg_map: SegmentMap) -> SegmentMap: ...


def hallway_seed(base_seed: int, hallway: int) -> int:
    """The sampler seed of one hallway: drawn from ``SeedSequence([base_seed, hallway])``, so
    hallways get independent random streams and the same base seed gives the same map."""
    return int(np.random.SeedSequence([int(base_seed), int(hallway)]).generate_state(1)[0])


def _for_hallway(labeler: SupportsPredict, h: int) -> SupportsPredict:
    """A shallow copy of a labeller with a ``seed`` attribute, seeded for hallway ``h``; other
    labellers as they are."""
    base = getattr(labeler, "seed", None)
    if not isinstance(base, int) or isinstance(base, bool):
        return labeler
    seeded = copy.copy(labeler)
    seeded.seed = hallway_seed(base, h)  # type: ignore[attr-defined]
    return seeded


def resolve_labeler(model: str | Path | SupportsPredict | None) -> SupportsPredict:
    """The labeller to use: a given object, a model file, or (None) the shipped default model."""
    from romap.labeler import Labeler  # noqa: PLC0415  (the model is heavy; extraction needs none)
    from romap.learning.defaults import default_model  # noqa: PLC0415

    if model is None:
        return default_model()
    if isinstance(model, str | Path):
        return Labeler.load(model)
    return model


def resolve_room_labeler(room_model: str | Path | SupportsPredict | None,
                         labeler: SupportsPredict) -> SupportsPredict:
    """The labeller of rooms and halls: a given object, a model file, or (None) the shipped
    room model (:mod:`romap.regions.room_model`) with ``labeler``'s integer seed."""
    if room_model is not None:
        return resolve_labeler(room_model)
    from romap.regions.room_model import default_room_model  # noqa: PLC0415

    room = default_room_model()
    base = getattr(labeler, "seed", None)
    if isinstance(base, int) and not isinstance(base, bool):
        room.seed = base
    return room


def label_hallways(seg_map: SegmentMap, labeler: SupportsPredict, *,
                   progress: bool = False,
                   room_model: str | Path | SupportsPredict | None = None) -> SegmentMap:
    """A copy of the map with every region labelled (every hallway, when the map has no
    regions); segments in no region stay unlabelled (with NaN marginals, written as null, when
    the labeller gives marginals).

    A labeller with an integer ``seed`` (a :class:`romap.labeler.Labeler`) labels region (or
    hallway) ``r`` with seed :func:`hallway_seed` ``(seed, r)``, not the same random stream for
    every unit; a hallway's region id is its hallway index, so hallways keep their seeds. Rooms
    and halls are labelled by ``room_model`` (:func:`resolve_room_labeler`: None is the shipped
    room model), then the labels the region's geometry rules out are removed
    (:func:`romap.regions.room_rules.apply_room_rules`).
    """
    from tqdm import tqdm  # noqa: PLC0415

    out = seg_map.copy()
    out.inference = None  # set again below by a labeller that says how it labelled
    marginals = np.full((len(out), 3), np.nan)
    inference = np.full(len(out), NO_INFERENCE, dtype=np.int8)
    units = _units(out)
    by_region = out.regions is not None and bool(out.region_table)
    rooms = [u for u in units if by_region and out.region_table[u].kind != "hallway"]
    room_labeler = resolve_room_labeler(room_model, labeler) if rooms else labeler
    if by_region:
        from romap.regions.room_rules import apply_room_rules  # noqa: PLC0415
    for unit, (idx, view) in tqdm(units.items(), desc="labelling regions", unit="region",
                                  disable=not progress, file=sys.stderr):
        model = room_labeler if unit in rooms else labeler
        labelled = _for_hallway(model, unit).predict(view)
        if by_region:
            labelled = apply_room_rules(view, out.region_table[unit], labelled)
        out.labels[idx] = labelled.labels
        if labelled.marginals is not None:
            marginals[idx] = labelled.marginals
        if labelled.inference is not None:  # a labeller that says how (exact, sampled)
            inference[idx] = labelled.inference
            out.inference = inference
    held = np.zeros(len(out), dtype=bool)
    for idx, _ in units.values():
        held[idx] = True
    if held.any() and np.all(np.isfinite(marginals[held])):
        # Unlabelled segments keep NaN marginals (written as null): no made-up 1/3 each.
        out.marginals = marginals
    return out


def _units(seg_map: SegmentMap) -> dict[int, tuple[np.ndarray, SegmentMap]]:
    """Labelling unit id -> (positions in the map, view to label): regions, else hallways."""
    if seg_map.regions is None or not seg_map.region_table:
        return {h: (idx, seg_map.subset(idx)) for h in seg_map.hallway_ids
                for idx in [np.flatnonzero(seg_map.hallways == h)]}
    from romap.regions.units import unit_view  # noqa: PLC0415  (only maps with regions)

    units = {}
    for rid, region in sorted(seg_map.region_table.items()):
        idx, view = unit_view(seg_map, region)
        if len(idx):
            units[rid] = (idx, view)
    return units


__all__ = ["SupportsPredict", "hallway_seed", "label_hallways", "resolve_labeler",
           "resolve_room_labeler"]
