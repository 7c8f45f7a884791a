"""How rooms and halls are labelled, chosen on simulated buildings the benchmark never shows.

Usage: ``python benchmarks/room_model_choice.py [--seeds SEED ...] [--cache DIR]
[--only NAME ...]``. Default: 4-fold cross-validation over buildings 100-107 (two buildings per
fold; ``romap.sim.room_training``), fixed before any result was seen; the prior std was then
settled with ``--seeds 100 ... 115`` (8 folds). Seeds 0-3 are the benchmark's and never used
here. Scored: the room and hall segments of the held-out buildings. Candidates:

* ``default``: the shipped hallway model on room units (round two's first session);
* ``default+rules``: the same, then the room rules (:mod:`romap.regions.room_rules`: Wall only
  on a wall line, free-standing segments Other);
* ``room s=S``: a room model trained (pseudo-likelihood, ``all`` features, prior std S) on the
  room units of the other folds' buildings, with and without the rules.

``--wall-lines NAME`` recomputes every room's and hall's wall lines and wall groups on the
cached maps with one of :data:`WALL_LINE_SETTINGS` before cutting the units (the room model of
each fold is then trained on those groups too); ``--features NAME`` trains the room models
with another feature set of :data:`romap.model.FEATURE_SETS` (default ``all``); ``--jitter``
trains on each unit and a jittered copy (:func:`romap.sim.room_training.with_jittered`).

Prints, per candidate, the cross-validated accuracy and confusion matrix (rows true W D O).
"""

from __future__ import annotations

import argparse
from dataclasses import replace

import numpy as np

from romap.learning.training import RomapLearner
from romap.pipeline import resolve_labeler
from romap.regions.params import RegionParams
from romap.regions.room_rules import apply_room_rules
from romap.regions.segments import room_wall_lines
from romap.segment_map import Region, SegmentMap
from romap.sim.room_training import building_maps, room_units, with_jittered

#: Candidates: name, prior std of the room model (None: the default model), rules on.
CANDIDATES = (("default", None, False), ("default+rules", None, True),
              ("room s=0.3 +rules", 0.3, True), ("room s=0.5 +rules", 0.5, True),
              ("room s=1 +rules", 1.0, True), ("room s=1.5 +rules", 1.5, True),
              ("room s=3 +rules", 3.0, True), ("room s=1", 1.0, False))

Unit = tuple[SegmentMap, Region]

#: Wall-line finders compared with ``--wall-lines``: name -> RegionParams changes.
WALL_LINE_SETTINGS = {
    "two": {},
    "all": {"wall_lines_per_direction": None},
    "two+dirs": {"extra_wall_directions": True},
    "all+dirs": {"wall_lines_per_direction": None, "extra_wall_directions": True},
    "two+short": {"min_wall_length": 0.5},
}


def with_wall_lines(seg_map: SegmentMap, params: RegionParams) -> SegmentMap:
    """``seg_map`` with every room's and hall's wall lines and wall groups found again."""
    groups = np.array(seg_map.wall_groups, copy=True)
    table = dict(seg_map.region_table)
    for rid, region in table.items():
        if region.kind == "hallway":
            continue
        idx = np.flatnonzero(seg_map.regions == rid)
        lines, g = room_wall_lines(seg_map, idx, params)
        groups[idx] = g
        table[rid] = replace(region, wall_lines=tuple(lines))
    return replace(seg_map, wall_groups=groups, region_table=table)


def _label(labeler, units: list[Unit], rules: bool, confusion: np.ndarray) -> None:
    for k, (unit, region) in enumerate(units):
        labeler.seed = k
        out = labeler.predict(unit)
        if rules:
            out = apply_room_rules(unit, region, out)
        np.add.at(confusion, (unit.true_labels, out.labels), 1)


def cross_validate(units: dict[int, list[Unit]], folds: list[list[int]], sigma: float | None,
                   rules: bool, *, features: str = "all", jitter: bool = False) -> np.ndarray:
    """Confusion matrix of one candidate over the held-out folds."""
    confusion = np.zeros((3, 3), dtype=int)
    default = resolve_labeler(None)
    for fold in folds:
        held = [u for s in fold for u in units[s]]
        if sigma is None:
            labeler = default
        else:
            train = [view for s in units if s not in fold for view, _ in units[s]]
            if jitter:
                train = with_jittered(train)
            labeler = RomapLearner(features, method="pl", sigma=sigma).fit(train)
        _label(labeler, held, rules, confusion)
    return confusion


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", nargs="*", type=int, default=list(range(100, 108)))
    parser.add_argument("--cache", default=None, help="cache folder of the building maps")
    parser.add_argument("--only", nargs="*", default=None, help="candidate names to run")
    parser.add_argument("--wall-lines", choices=sorted(WALL_LINE_SETTINGS), default=None,
                        help="find the rooms' wall lines again with this setting")
    parser.add_argument("--features", default="all",
                        help="feature set of the room models (romap.model.FEATURE_SETS)")
    parser.add_argument("--jitter", action="store_true",
                        help="train on the units and a jittered copy of each (room_training)")
    args = parser.parse_args()
    maps = building_maps(args.seeds, args.cache)
    if args.wall_lines is not None:
        params = RegionParams(**WALL_LINE_SETTINGS[args.wall_lines])
        maps = [with_wall_lines(m, params) for m in maps]
        print(f"wall lines: {args.wall_lines} {WALL_LINE_SETTINGS[args.wall_lines]}")
    units = {s: room_units(m) for s, m in zip(args.seeds, maps, strict=True)}
    folds = [args.seeds[i:i + 2] for i in range(0, len(args.seeds), 2)]
    n = sum(len(u) for us in units.values() for u, _ in us)
    print(f"features {args.features}, jitter {args.jitter}; {len(folds)}-fold "
          f"cross-validation over buildings {args.seeds}: "
          f"{sum(map(len, units.values()))} room/hall units, {n} segments")
    for name, sigma, rules in CANDIDATES:
        if args.only is not None and name not in args.only:
            continue
        c = cross_validate(units, folds, sigma, rules, features=args.features,
                           jitter=args.jitter)
        rows = " | ".join(" ".join(f"{v:3d}" for v in row) for row in c)
        print(f"{name:20s} accuracy {np.trace(c) / c.sum():6.1%}  confusion (true W D O) {rows}",
              flush=True)


if __name__ == "__main__":
    main()
