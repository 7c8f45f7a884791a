"""Where the labels of simulated buildings go wrong: confusion per region kind, and for rooms
the errors by room size, wall-line coverage, free-standing segments and whether the robot
entered the room.

Usage: ``python benchmarks/room_errors.py [--seeds SEED ...] [--cache DIR] [--room-model M]``.
Default: development buildings 120-135 (never the benchmark's 0-3, nor the shipped room
model's training set 100-115). Each building's map comes from the cache of
:mod:`romap.sim.room_training` (simulated once through the real pipeline) and is labelled as
``romap map`` labels it (``--wall-lines NAME``: the rooms' wall lines found again first, as
in ``room_model_choice.py``) (:func:`romap.labelling.label_hallways`, default ``--seed 0``): the
shipped hallway model in hallways, the room model (default: the shipped one) and the room
rules in rooms and halls. Nothing here chooses anything; it prints counts to read.
"""

from __future__ import annotations

import argparse
import warnings
from collections import Counter

import numpy as np
from room_model_choice import WALL_LINE_SETTINGS, with_wall_lines

from romap.labelling import label_hallways, resolve_labeler
from romap.regions.params import RegionParams
from romap.regions.room_rules import FREE_STANDING_MARGIN, free_standing
from romap.segment_map import NO_WALL_GROUP, SegmentMap
from romap.sim.generate import generate_world
from romap.sim.room_training import building_maps

NAMES = "WDO"
#: Room sizes (segments per room) the errors are broken down by.
SIZE_BINS = ((1, 2), (3, 5), (6, 10), (11, 10**9))
LENGTH_BINS = (0.0, 0.5, 1.0, 2.0, np.inf)


def _entered(seg_map: SegmentMap, rid: int, path: np.ndarray) -> bool:
    """True when the robot's path passes inside the region's outline."""
    from matplotlib.path import Path as PolygonPath  # noqa: PLC0415

    outline = np.asarray(seg_map.region_table[rid].outline, dtype=float).reshape(-1, 2)
    return len(outline) >= 3 and bool(PolygonPath(outline).contains_points(path).any())


def _rows(confusion: np.ndarray) -> str:
    return " | ".join(" ".join(f"{v:4d}" for v in row) for row in confusion)


def _acc(ok: int, n: int) -> str:
    return f"{ok / n:6.1%} of {n:4d}" if n else "     - of    0"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", nargs="*", type=int, default=list(range(120, 136)))
    parser.add_argument("--cache", default=None)
    parser.add_argument("--room-model", default=None, help="room model file (default shipped)")
    parser.add_argument("--wall-lines", choices=sorted(WALL_LINE_SETTINGS), default=None,
                        help="find the rooms' wall lines again with this setting")
    args = parser.parse_args()
    warnings.simplefilter("ignore")  # sampler notes per unit: counts are what is read here
    labeler = resolve_labeler(None)
    kinds: dict[str, np.ndarray] = {k: np.zeros((3, 3), int) for k in ("hallway", "room", "hall")}
    by_size = {b: [0, 0, 0] for b in SIZE_BINS}  # rooms, segments, right
    stats: Counter[str] = Counter()
    lengths = {lab: np.zeros((len(LENGTH_BINS) - 1, 2), int) for lab in range(3)}
    for seed, cached in zip(args.seeds, building_maps(args.seeds, args.cache), strict=True):
        seg_map = cached if args.wall_lines is None else with_wall_lines(
            cached, RegionParams(**WALL_LINE_SETTINGS[args.wall_lines]))
        out = label_hallways(seg_map, labeler, room_model=args.room_model)
        path = generate_world("building", seed=seed).trajectory[:, 1:3]
        truth, pred = out.true_labels, out.labels
        for rid, region in out.region_table.items():
            idx = np.flatnonzero((out.regions == rid) & (truth >= 0))
            if len(idx) == 0:
                continue
            np.add.at(kinds[region.kind], (truth[idx], pred[idx]), 1)
            if region.kind != "room":
                continue
            right = truth[idx] == pred[idx]
            b = next(b for b in SIZE_BINS if b[0] <= len(idx) <= b[1])
            by_size[b][0] += 1
            by_size[b][1] += len(idx)
            by_size[b][2] += int(right.sum())
            entered = _entered(out, rid, path)
            stats["rooms entered" if entered else "rooms seen from outside"] += 1
            stats["segments in entered rooms" if entered else "segments in rooms seen from "
                  "outside"] += len(idx)
            on_line = out.wall_groups[idx] != NO_WALL_GROUP
            free = free_standing(out.subset(idx), region.outline, FREE_STANDING_MARGIN)
            for t, p, line, fr, length in zip(truth[idx], pred[idx], on_line, free,
                                              out.lengths[idx], strict=True):
                where = "free-standing" if fr else ("on a wall line" if line else
                                                    "on no wall line")
                stats[f"true {NAMES[t]} {where}"] += 1
                if t != p:
                    stats[f"error true {NAMES[t]} as {NAMES[p]}, {where}"] += 1
                k = int(np.searchsorted(LENGTH_BINS, length, side="right")) - 1
                lengths[int(t)][k] += (1, int(t == p))
    print(f"buildings {args.seeds}")
    for kind, c in kinds.items():
        print(f"{kind:8s} accuracy {_acc(int(np.trace(c)), int(c.sum()))}  "
              f"confusion (true W D O) {_rows(c)}")
    print("rooms by segments per room (rooms, accuracy):")
    for (lo, hi), (n_rooms, n_seg, ok) in by_size.items():
        label = f"{lo}-{hi}" if hi < 10**9 else f"{lo}+"
        print(f"  {label:6s} {n_rooms:4d} rooms  {_acc(ok, n_seg)}")
    print("room segments by true label and length (accuracy):")
    for t in range(3):
        parts = "  ".join(f"[{LENGTH_BINS[k]:.1f},{LENGTH_BINS[k + 1]:.1f}) {_acc(*row[::-1])}"
                          for k, row in enumerate(lengths[t]))
        print(f"  true {NAMES[t]}: {parts}")
    for key in sorted(stats):
        print(f"  {key}: {stats[key]}")


if __name__ == "__main__":
    main()
