"""Benchmark: regions on the shared corrected logs and on simulated buildings.

Usage: ``python benchmarks/bench_regions.py [--logs NAME ...] [--seeds N ...]``. Defaults: the
six shared corrected logs and simulated buildings of seeds 0, 1, 2. Per log: segments, the share
of segments in a region and labelled (target >= 95%), hallways / rooms / halls found against the
corridors a person sees in the log's overview (:data:`EYE_COUNTS`, looked at picture by
picture; docs/extraction.md), seconds of extraction + region finding and of labelling. Per
simulated building: segments, segment accuracy of the labels against the world's truth (target
>= 90%), accuracy in hallways, rooms and halls, corridor pieces found / present and spurious
hallways. Labellers: the shipped default model in hallways, the shipped room model in rooms and
halls (trained on simulated buildings 100-115, never on seeds 0-2; romap.regions.room_model).
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

from romap import pipeline
from romap.io.carmen import read_carmen
from romap.segment_map import NO_REGION
from romap.sim.generate import generate_world
from romap.sim.laser import simulate_scans
from romap.sim.region_scores import corridor_scores
from romap.sim.truth import assign_truth, hit_counts

LOGS = Path(__file__).resolve().parents[1].parent / "shared" / "data" / "radish-logs" / "corrected"
NAMES = ("aces", "csail", "freiburg-079", "freiburg-101", "intel", "seattle")
#: Corridors a person sees in each log's overview picture (docs/extraction.md says which).
EYE_COUNTS = {"aces": 6, "csail": 8, "freiburg-079": 2, "freiburg-101": 2, "intel": 5,
              "seattle": 5}


def _kinds(seg_map) -> str:
    kinds = [r.kind for r in seg_map.region_table.values()]
    return f"{kinds.count('hallway')}/{kinds.count('room')}/{kinds.count('hall')}"


def run_log(name: str, labeler) -> None:
    log = read_carmen(LOGS / f"{name}-corrected.log.gz")
    t0 = time.perf_counter()
    found = pipeline.extract_regions(log)
    t1 = time.perf_counter()
    labelled = pipeline.label_hallways(found.seg_map, labeler)
    t2 = time.perf_counter()
    m = labelled
    share = float(np.mean(m.labels >= 0)) if len(m) else 0.0
    loose = int(np.sum(m.regions == NO_REGION))
    print(f"{name:13s} {len(m):5d} segments  labelled {share:6.1%}  in no region {loose:3d}  "
          f"hallways/rooms/halls {_kinds(m):9s} (corridors seen {EYE_COUNTS[name]})  "
          f"extract+regions {t1 - t0:5.1f} s  label {t2 - t1:5.1f} s", flush=True)


def run_building(seed: int, labeler) -> None:
    world = generate_world("building", seed=seed)
    t0 = time.perf_counter()
    sim = simulate_scans(world, seed=seed)
    t1 = time.perf_counter()
    found = pipeline.extract_regions(sim.log)
    hits = hit_counts(sim.hits, sim.log.beam_ranges, len(sim.surfaces))
    seg_map, _ = assign_truth(found.seg_map, sim.surfaces, visible=hits > 0)
    labelled = pipeline.label_hallways(seg_map, labeler)
    t2 = time.perf_counter()
    m = labelled
    right = m.labels == m.true_labels
    kind = np.array([m.region_table[r].kind if r >= 0 else "" for r in m.regions])
    parts = ", ".join(f"{k}s {right[kind == k].mean():6.1%} of {int(np.sum(kind == k))}"
                      for k in ("hallway", "room", "hall") if np.any(kind == k))
    sc = corridor_scores(m, world.hallways)
    print(f"building {seed:3d} {len(m):5d} segments  accuracy {right.mean():6.1%}  ({parts})  "
          f"corridors {sc.found}/{sc.present} (+{sc.spurious} spurious)  regions {_kinds(m):8s}"
          f"  simulate {t1 - t0:4.1f} s  map {t2 - t1:5.1f} s", flush=True)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--logs", nargs="*", default=list(NAMES), choices=NAMES)
    parser.add_argument("--seeds", nargs="*", type=int, default=[0, 1, 2])
    args = parser.parse_args()
    labeler = pipeline.resolve_labeler(None)
    for name in args.logs:
        run_log(name, labeler)
    for seed in args.seeds:
        run_building(seed, labeler)


if __name__ == "__main__":
    main()
