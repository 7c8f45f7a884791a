"""How rooms and halls are labelled, chosen on simulated buildings the benchmark never shows.

Usage: ``python benchmarks/room_model_choice.py [--train SEED ...] [--validate SEED ...]``.
Defaults, fixed before any result was seen: train on buildings 100-105, validate on 106-107
(``romap.sim.room_training``; seeds 0-2 are the benchmark's and never used here). Candidates:

* ``default``: the shipped hallway model on room units (round two's first session);
* ``+lines``: in rooms a segment on no wall line cannot be Wall;
* ``+free M``: ... and one standing more than M m inside the region's outline is Other
  (:mod:`romap.regions.room_rules`);
* ``room``: a model trained (pseudo-likelihood, ``all`` features) on the room units of the
  training buildings, alone and with the rules.

Prints, per candidate, validation accuracy of room and hall segments and its confusion matrix;
the rules, which learn nothing, also over all training and validation buildings.
"""

from __future__ import annotations

import argparse

import numpy as np

from romap.labels import Label
from romap.learning.training import RomapLearner
from romap.pipeline import resolve_labeler
from romap.regions.room_rules import apply_room_rules
from romap.segment_map import Region, SegmentMap
from romap.sim.room_training import building_maps, room_units

#: Candidates: name, model ("default" / "room"), rules (None: none; else the free margin or
#: "lines" for the wall-line rule alone).
CANDIDATES = (("default", "default", None), ("default+lines", "default", "lines"),
              ("default+lines+free 0.5", "default", 0.5),
              ("default+lines+free 1.0", "default", 1.0),
              ("room", "room", None), ("room+lines+free 0.5", "room", 0.5))


def _score(labeler, units: list[tuple[SegmentMap, Region]], rules) -> tuple[float, np.ndarray]:
    confusion = np.zeros((3, 3), dtype=int)
    for k, (unit, region) in enumerate(units):
        labeler.seed = k
        out = labeler.predict(unit)
        if rules is not None:
            out = apply_room_rules(unit, region, out,
                                   margin=None if rules == "lines" else rules)
        np.add.at(confusion, (unit.true_labels, out.labels), 1)
    return float(np.trace(confusion) / confusion.sum()), confusion


def _line(name: str, acc: float, confusion: np.ndarray) -> str:
    rows = " | ".join(" ".join(f"{v:3d}" for v in row) for row in confusion)
    return f"{name:24s} rooms/halls accuracy {acc:6.1%}  confusion (true W D O) {rows}"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--train", nargs="*", type=int, default=list(range(100, 106)))
    parser.add_argument("--validate", nargs="*", type=int, default=[106, 107])
    parser.add_argument("--cache", default=None)
    args = parser.parse_args()
    train = [u for m in building_maps(args.train, args.cache) for u in room_units(m)]
    valid = [u for m in building_maps(args.validate, args.cache) for u in room_units(m)]
    truth = np.concatenate([u.true_labels for u, _ in valid])
    print(f"train: {len(train)} room units, {sum(len(u) for u, _ in train)} segments; "
          f"validate: {len(valid)} units, {len(truth)} segments "
          f"(W/D/O {', '.join(str(int(np.sum(truth == lab))) for lab in Label)})")
    models = {"default": resolve_labeler(None),
              "room": RomapLearner("all", method="pl").fit([u for u, _ in train])}
    for name, model, rules in CANDIDATES:
        print(_line(name, *_score(models[model], valid, rules)))
    print("rules of the default model over training and validation buildings:")
    for name, model, rules in CANDIDATES[:4]:
        print(_line(name, *_score(models[model], train + valid, rules)))


if __name__ == "__main__":
    main()
