"""Region and label outcomes on simulated buildings for fusion settings, simulations cached.

Run from the repository root: ``python benchmarks/fusion_buildings.py --seeds 100 101
--straight 0.06 inf [--ref-src OLD/src] [--cache DIR]``. Each building (``romap.sim``,
``building`` style) is simulated once and kept in ``--cache`` (pickled, so later runs skip the
simulation); then, per setting, the pipeline (extraction, fusion with that ``straight_tolerance``,
regions, the shipped labellers) runs on it and prints what ``bench_regions.py`` prints: segments,
segment accuracy against the truth, per region kind, corridor pieces found / present and
spurious hallways. ``--ref-src`` adds the same run with another tree's romap, in a subprocess.
Seeds 100-115 are the development buildings (tolerances are chosen there); 0-3 are issue 10's
test set, run once with the chosen setting.
"""

from __future__ import annotations

import argparse
import json
import os
import pickle
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def simulated(seed: int, cache: Path):
    """(world, simulated log) of building ``seed``, from the cache when there."""
    path = cache / f"building-{seed}.pkl"
    if path.is_file():
        return pickle.loads(path.read_bytes())
    from romap.sim.generate import generate_world  # noqa: PLC0415
    from romap.sim.laser import simulate_scans  # noqa: PLC0415

    world = generate_world("building", seed=seed)
    out = (world, simulate_scans(world, seed=seed))
    path.write_bytes(pickle.dumps(out))
    return out


def score(seed: int, cache: Path, straight: float | None) -> dict:
    """Outcomes of the romap on sys.path on building ``seed`` (``straight`` None: its default)."""
    import dataclasses  # noqa: PLC0415

    import numpy as np  # noqa: PLC0415

    from romap import pipeline  # noqa: PLC0415
    from romap.sim.region_scores import corridor_scores  # noqa: PLC0415
    from romap.sim.truth import assign_truth, hit_counts  # noqa: PLC0415

    world, sim = simulated(seed, cache)
    params = pipeline.PipelineParams()
    if straight is not None:
        params = dataclasses.replace(params, fusion=dataclasses.replace(
            params.fusion, straight_tolerance=straight))
    found = pipeline.extract_regions(sim.log, params)
    hits = hit_counts(sim.hits, sim.log.beam_ranges, len(sim.surfaces))
    seg_map, _ = assign_truth(found.seg_map, sim.surfaces, visible=hits > 0)
    m = pipeline.label_hallways(seg_map, pipeline.resolve_labeler(None))
    right = m.labels == m.true_labels
    kind = np.array([m.region_table[r].kind if r >= 0 else "" for r in m.regions])
    sc = corridor_scores(m, world.hallways)
    return {"segments": len(m), "right": int(right.sum()),
            **{k: [int(right[kind == k].sum()), int(np.sum(kind == k))]
               for k in ("hallway", "room", "hall")},
            "corridors": [sc.found, sc.present, sc.spurious]}


def _ref(src: Path, seed: int, cache: Path) -> dict:
    code = (f"import json, sys, pathlib; sys.path.insert(0, {str(ROOT)!r}); "
            f"from benchmarks.fusion_buildings import score; "
            f"print(json.dumps(score({seed}, pathlib.Path({str(cache)!r}), None)))")
    done = subprocess.run([sys.executable, "-c", code], env=dict(os.environ, PYTHONPATH=str(src)),
                          capture_output=True, text=True, check=True)
    return json.loads(done.stdout.strip().splitlines()[-1])


def _line(name: str, seed: int, r: dict) -> str:
    kinds = "  ".join(f"{k} {r[k][0]}/{r[k][1]}" for k in ("hallway", "room", "hall"))
    f, p, s = r["corridors"]
    return (f"{name:8s} building {seed:3d}  {r['segments']:4d} segments  accuracy "
            f"{r['right'] / max(r['segments'], 1):6.1%}  ({kinds})  corridors {f}/{p} (+{s})")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", nargs="+", type=int, required=True)
    parser.add_argument("--straight", nargs="+", type=float, default=[0.06])
    parser.add_argument("--ref-src", type=Path)
    parser.add_argument("--cache", type=Path, default=Path("/tmp/romap-fusion-buildings"))
    args = parser.parse_args()
    sys.path.insert(0, str(ROOT / "src"))
    args.cache.mkdir(parents=True, exist_ok=True)
    totals: dict = {}
    for seed in args.seeds:
        simulated(seed, args.cache)
        runs = {f"st={s:g}": score(seed, args.cache, s) for s in args.straight}
        if args.ref_src:
            runs["ref"] = _ref(args.ref_src.resolve(), seed, args.cache)
        for name, r in runs.items():
            print(_line(name, seed, r), flush=True)
            t = totals.setdefault(name, {"right": 0, "segments": 0, "found": 0, "present": 0,
                                         "spurious": 0})
            t["right"] += r["right"]
            t["segments"] += r["segments"]
            t["found"] += r["corridors"][0]
            t["present"] += r["corridors"][1]
            t["spurious"] += r["corridors"][2]
    for name, t in totals.items():
        print(f"{name:8s} all: accuracy {t['right'] / max(t['segments'], 1):.1%} of "
              f"{t['segments']} segments, corridors {t['found']}/{t['present']} "
              f"(+{t['spurious']} spurious)")
    print(json.dumps(totals, separators=(",", ":")))


if __name__ == "__main__":
    main()
