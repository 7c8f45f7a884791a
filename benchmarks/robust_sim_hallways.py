"""V1 of the robustness protocol (docs/evaluation.md, "Robustness to unseen door types").

Simulated hallways (styles office, university, lab; seeds 0-3; 30 m) are extracted with the
pipeline and labelled against the simulator's truth by models trained on all four shared maps
(pseudo-likelihood, sigma 1.0, as the shipped default). Extractions are cached as pickles in
``--cache`` (default /tmp/romap-robust) because they do not depend on the model.

Run: ``PYTHONPATH=src python benchmarks/robust_sim_hallways.py --features all all_t``
"""

from __future__ import annotations

import argparse
import pickle
from pathlib import Path

import numpy as np

from romap.io import read_map
from romap.labeler import Labeler
from romap.labels import Label
from romap.pipeline import label_hallways
from romap.sim import generate_world
from romap.sim.demo import extract_with_truth
from romap.sim.run import simulate_to_dir

STYLES = ("office", "university", "lab")
SEEDS = (0, 1, 2, 3)
SHARED = Path(__file__).resolve().parents[1] / ".." / "shared" / "data" / "radish-segments"


def extracted(style: str, seed: int, cache: Path):
    """The extracted map (with truth labels) of one simulated hallway, cached."""
    path = cache / f"{style}{seed}.pkl"
    if path.is_file():
        return pickle.loads(path.read_bytes())
    world = generate_world(style, seed=seed, hallway_length=(30.0, 30.0))
    files = simulate_to_dir(world, cache / f"{style}{seed}", seed=seed, picture=None)
    seg_map, _ = extract_with_truth(world, files)
    path.write_bytes(pickle.dumps(seg_map))
    return seg_map


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--features", nargs="+", default=["all"])
    ap.add_argument("--sigma", type=float, default=1.0)
    ap.add_argument("--segments", type=Path, default=SHARED)
    ap.add_argument("--cache", type=Path, default=Path("/tmp/romap-robust"))
    args = ap.parse_args()
    args.cache.mkdir(parents=True, exist_ok=True)
    maps = {(s, k): extracted(s, k, args.cache) for s in STYLES for k in SEEDS}
    train = [read_map(p) for p in sorted(args.segments.glob("*.map"))]
    for feats in args.features:
        labeler = Labeler(features=feats, sigma=args.sigma).fit(train)
        row = []
        for style in STYLES:
            right = total = doors = found = 0
            for seed in SEEDS:
                out = label_hallways(maps[style, seed], labeler)
                ok = (out.labels >= 0) & (out.true_labels >= 0)
                right += int(np.sum(out.labels[ok] == out.true_labels[ok]))
                total += int(ok.sum())
                door = ok & (out.true_labels == Label.DOOR)
                doors += int(door.sum())
                found += int(np.sum(out.labels[door] == Label.DOOR))
            row.append(f"{style} {100.0 * right / max(total, 1):.1f}% ({right}/{total}), "
                       f"doors found {found}/{doors}")
        print(f"{feats}: " + ", ".join(row), flush=True)


if __name__ == "__main__":
    main()
