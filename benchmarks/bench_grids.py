"""Benchmark: occupancy grids -> regions and doorways, scored with ipa's room-segmentation metric.

Usage: ``python benchmarks/bench_grids.py [--seeds 200 201] [--resolution 0.05]`` (about 100 s)

Floor plans of every style (:mod:`romap.grids.floorplan`) are rendered to grids, once clean and
once with SLAM-like noise (specks, ragged wall faces; cleaned by :func:`romap.grids.clean`), and
written to and read back from map_server files, the way a user's map arrives. For each the
regions and doorways found (:func:`romap.grids.mapping.extract_grid_map`) are scored against the
plan's truth (:mod:`romap.evaluation.rooms`). Seeds 0-2 were used while developing the grid path
and seeds 100-102 once before the working resolution was added (see docs/grids.md); seeds
200-202 were first run with every parameter fixed (the default runs 200 and 201). Last, one grid
of about 1,000 x 1,000 cells is timed (a labs plan turned by 45 degrees at 0.04 m per cell), read
to regions.
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

import numpy as np

from romap.evaluation.rooms import doorway_scores, room_scores
from romap.grids.floorplan import PLAN_STYLES, FloorPlan, generate_floorplan
from romap.grids.mapping import extract_grid_map
from romap.grids.render import add_noise, render_floorplan, truth_labels
from romap.grids.write import write_map_server


def score(plan: FloorPlan, resolution: float, noise: bool, folder: Path) -> dict[str, float]:
    """Render, write, read back, find regions, score; seconds of the grid path."""
    grid = render_floorplan(plan, resolution)
    truth = truth_labels(plan, grid)
    if noise:
        grid = add_noise(grid, seed=int(plan.world.seed or 0))
    path = write_map_server(grid, folder / f"{plan.world.name}-{int(noise)}.yaml")
    t = time.perf_counter()
    found = extract_grid_map(path)
    seconds = time.perf_counter() - t
    rooms = room_scores(truth, found.cells, resolution ** 2)
    doors = doorway_scores([d.centre for d in plan.doorways], [d.centre for d in found.doorways])
    return {"recall": rooms.recall, "precision": rooms.precision, "n_true": rooms.n_true,
            "n_found": rooms.n_found, "door_recall": doors.recall,
            "door_precision": doors.precision, "cells": grid.cells.size, "seconds": seconds,
            "segments": len(found.seg_map)}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, nargs="+", default=[200, 201])
    parser.add_argument("--resolution", type=float, default=0.05)
    args = parser.parse_args()
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        print(f"{'plan':<14} {'noise':>5} {'cells':>8} {'rooms':>7} {'recall':>7} "
              f"{'precis.':>7} {'doors R':>7} {'doors P':>7} {'s':>6}")
        for style in PLAN_STYLES:
            for seed in args.seeds:
                plan = generate_floorplan(style, seed, rotation=float(seed % 7) * 5.0)
                for noise in (False, True):
                    r = score(plan, args.resolution, noise, folder)
                    rows.append(r)
                    print(f"{plan.world.name:<14} {'yes' if noise else 'no':>5} "
                          f"{r['cells']:>8} {r['n_true']:>3}/{r['n_found']:<3} "
                          f"{r['recall']:>7.3f} {r['precision']:>7.3f} {r['door_recall']:>7.3f} "
                          f"{r['door_precision']:>7.3f} {r['seconds']:>6.2f}", flush=True)
        mean = {k: float(np.mean([r[k] for r in rows])) for k in
                ("recall", "precision", "door_recall", "door_precision")}
        print(f"mean over {len(rows)} grids: room recall {mean['recall']:.3f}, precision "
              f"{mean['precision']:.3f}; doorway recall {mean['door_recall']:.3f}, precision "
              f"{mean['door_precision']:.3f}")
        big = generate_floorplan("labs", 7, rotation=45.0)
        r = score(big, 0.04, False, folder)
        side = round(float(np.sqrt(r["cells"])))
        print(f"timing: {r['cells']:,} cells (about {side} x {side}), {r['segments']} segments: "
              f"{r['seconds']:.2f} s from map_server file to regions and doorways")


if __name__ == "__main__":
    main()
