"""V2 of the robustness protocol: the wide-door stress test (docs/evaluation.md).

Leave-one-environment-out folds over the four shared maps; the training maps are unchanged, the
test map's true Doors are stretched ``--stretch`` times (default 1.8) about their midpoints.
Prints the pooled accuracy and the share of true Doors labelled Door, per feature set.

Run: ``PYTHONPATH=src python benchmarks/stress_wide_doors.py --features all all_t --sigma 1``
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from romap.io import read_map
from romap.labeler import Labeler
from romap.labels import Label
from romap.segment_map import SegmentMap

SHARED = Path(__file__).resolve().parents[1] / ".." / "shared" / "data" / "radish-segments"


def stretch_doors(seg_map: SegmentMap, factor: float) -> SegmentMap:
    """A copy with every true Door scaled by ``factor`` about its midpoint."""
    out = seg_map.copy()
    door = out.true_labels == Label.DOOR
    mid = 0.5 * (out.starts[door] + out.ends[door])
    out.starts[door] = mid + factor * (out.starts[door] - mid)
    out.ends[door] = mid + factor * (out.ends[door] - mid)
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--features", nargs="+", default=["all"])
    ap.add_argument("--sigma", type=float, default=1.0)
    ap.add_argument("--stretch", type=float, default=1.8)
    ap.add_argument("--segments", type=Path, default=SHARED)
    args = ap.parse_args()
    paths = sorted(args.segments.glob("*.map"))
    maps = {p.stem: read_map(p) for p in paths}
    for feats in args.features:
        right = total = doors = doors_found = 0
        per = []
        for env, test in maps.items():
            train = [m for e, m in maps.items() if e != env]
            labeler = Labeler(features=feats, sigma=args.sigma).fit(train)
            out = labeler.predict(stretch_doors(test, args.stretch))
            ok = out.true_labels >= 0
            hit = int(np.sum(out.labels[ok] == out.true_labels[ok]))
            is_door = out.true_labels == Label.DOOR
            right, total = right + hit, total + int(ok.sum())
            doors += int(is_door.sum())
            doors_found += int(np.sum(out.labels[is_door] == Label.DOOR))
            per.append(f"{env} {100.0 * hit / ok.sum():.1f}%")
        print(f"{feats} sigma {args.sigma:g} stretch {args.stretch:g}: pooled "
              f"{100.0 * right / total:.1f}% ({right}/{total}), doors found "
              f"{100.0 * doors_found / doors:.1f}% ({doors_found}/{doors}); " + ", ".join(per),
              flush=True)


if __name__ == "__main__":
    main()
