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

Prints, per candidate, the cross-validated accuracy and confusion matrix (rows true W D O).
"""

from __future__ import annotations

import argparse

import numpy as np

from romap.learning.training import RomapLearner
from romap.pipeline import resolve_labeler
from romap.regions.room_rules import apply_room_rules
from romap.segment_map import Region, SegmentMap
from romap.sim.room_training import building_maps, room_units

#: Candidates: name, prior std of the room model (None: the default model), rules on.
CANDIDATES = (("default", None, False), ("default+rules", None, True),
              ("room s=0.3 +rules", 0.3, True), ("room s=0.5 +rules", 0.5, True),
              ("room s=1 +rules", 1.0, True), ("room s=1.5 +rules", 1.5, True),
              ("room s=3 +rules", 3.0, True), ("room s=1", 1.0, False))

Unit = tuple[SegmentMap, Region]


def _label(labeler, units: list[Unit], rules: bool, confusion: np.ndarray) -> None:
    for k, (unit, region) in enumerate(units):
        labeler.seed = k
        out = labeler.predict(unit)
        if rules:
            out = apply_room_rules(unit, region, out)
        np.add.at(confusion, (unit.true_labels, out.labels), 1)


def cross_validate(units: dict[int, list[Unit]], folds: list[list[int]], sigma: float | None,
                   rules: bool) -> np.ndarray:
    """Confusion matrix of one candidate over the held-out folds."""
    confusion = np.zeros((3, 3), dtype=int)
    default = resolve_labeler(None)
    for fold in folds:
        held = [u for s in fold for u in units[s]]
        if sigma is None:
            labeler = default
        else:
            train = [view for s in units if s not in fold for view, _ in units[s]]
            labeler = RomapLearner("all", method="pl", sigma=sigma).fit(train)
        _label(labeler, held, rules, confusion)
    return confusion


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", nargs="*", type=int, default=list(range(100, 108)))
    parser.add_argument("--cache", default=None, help="cache folder of the building maps")
    parser.add_argument("--only", nargs="*", default=None, help="candidate names to run")
    args = parser.parse_args()
    maps = building_maps(args.seeds, args.cache)
    units = {s: room_units(m) for s, m in zip(args.seeds, maps, strict=True)}
    folds = [args.seeds[i:i + 2] for i in range(0, len(args.seeds), 2)]
    n = sum(len(u) for us in units.values() for u, _ in us)
    print(f"{len(folds)}-fold cross-validation over buildings {args.seeds}: "
          f"{sum(map(len, units.values()))} room/hall units, {n} segments")
    for name, sigma, rules in CANDIDATES:
        if args.only is not None and name not in args.only:
            continue
        c = cross_validate(units, folds, sigma, rules)
        rows = " | ".join(" ".join(f"{v:3d}" for v in row) for row in c)
        print(f"{name:20s} accuracy {np.trace(c) / c.sum():6.1%}  confusion (true W D O) {rows}",
              flush=True)


if __name__ == "__main__":
    main()
