"""Benchmark: occupancy grids -> regions and doorways, scored with ipa's room-segmentation metric.

Usage::

    python benchmarks/bench_grids.py [--seeds 200 201] [--no-noise] [--ref-src DIR]
    python benchmarks/bench_grids.py --logs intel freiburg-079 [--ref-src DIR]
    python benchmarks/bench_grids.py --raycast --seeds 300 301 [--cache DIR] [--ref-src DIR]

Floor plans of every style (:mod:`romap.grids.floorplan`) are rendered to grids, once clean and
once with SLAM-like noise (specks, ragged wall faces; cleaned by :func:`romap.grids.clean`), and
written to and read back from map_server files, the way a user's map arrives. For each the
regions and doorways found (:func:`romap.grids.mapping.extract_grid_map`) are scored against the
plan's truth (:mod:`romap.evaluation.rooms`). Which seeds were used for which choice is in
docs/grids.md (development 0-2 and 100-119; held out 200-206; ray-cast development 300-303).
Last, one grid of about 1,000 x 1,000 cells is timed (a labs plan turned by 45 degrees at
0.04 m per cell).

``--logs`` ray-casts shared corrected logs at 0.05 m and scores them against the rooms drawn by
hand in ``benchmarks/truth/NAME-rooms.json`` (:mod:`romap.grids.truth`; scored on the drawn area
only).

``--raycast`` scans each plan with the simulated laser and ray-casts the log into the grid
(:mod:`romap.grids.raycast_plan`): walls seen from one side, ragged unknown borders, holes, as
in a SLAM user's map; the development set for real grids. ``--cache DIR`` keeps those grids
(map_server files and truth) so that later runs score the very same grids without re-casting.
``--styles`` picks plan styles (default: all, including ``curved``).

``--ref-src DIR`` also runs the region finding of another source tree (e.g. an exported older
commit's ``src``) on the very same map_server files, in a child process, and prints its scores
beside this tree's: before and after in the same run.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from romap.evaluation.rooms import doorway_scores, room_scores
from romap.grids.floorplan import PLAN_STYLES, generate_floorplan
from romap.grids.mapping import extract_grid_map
from romap.grids.render import add_noise, render_floorplan, truth_labels
from romap.grids.write import write_map_server

LOGS = Path(__file__).resolve().parents[1] / ".." / "shared" / "data" / "radish-logs" / "corrected"
TRUTH = Path(__file__).resolve().parent / "truth"

_CHILD = """
import json, sys, time
import numpy as np
from romap.grids.mapping import extract_grid_map
t = time.perf_counter()
found = extract_grid_map(sys.argv[1])
seconds = time.perf_counter() - t
np.save(sys.argv[2], found.cells)
json.dump({"doorways": [list(d.centre) for d in found.doorways], "seconds": seconds,
           "segments": len(found.seg_map)}, open(sys.argv[3], "w"))
"""


def extract(path: Path, ref_src: str | None) -> tuple[np.ndarray, np.ndarray, float, int]:
    """Region ids per cell, doorway centres, seconds and segment count of one grid file, found
    by this tree or (``ref_src``) by the tree at that path in a child process."""
    if ref_src is None:
        t = time.perf_counter()
        found = extract_grid_map(path)
        seconds = time.perf_counter() - t
        doors = np.array([d.centre for d in found.doorways], dtype=float).reshape(-1, 2)
        return found.cells, doors, seconds, len(found.seg_map)
    cells_path, info_path = path.with_suffix(".cells.npy"), path.with_suffix(".info.json")
    env = {**os.environ, "PYTHONPATH": ref_src}
    subprocess.run([sys.executable, "-c", _CHILD, str(path), str(cells_path), str(info_path)],
                   check=True, env=env)
    info = json.loads(info_path.read_text())
    doors = np.array(info["doorways"], dtype=float).reshape(-1, 2)
    return np.load(cells_path), doors, info["seconds"], info["segments"]


def scores(truth: np.ndarray, true_doors: np.ndarray, cells: np.ndarray, doors: np.ndarray,
           cell_area: float) -> dict[str, float]:
    rooms = room_scores(truth, cells, cell_area)
    d = doorway_scores(true_doors, doors)
    return {"recall": rooms.recall, "precision": rooms.precision, "n_true": rooms.n_true,
            "n_found": rooms.n_found, "door_recall": d.recall, "door_precision": d.precision}


def _line(name: str, tree: str, r: dict[str, float], seconds: float) -> str:
    return (f"{name:<14} {tree:<5} {r['n_true']:>3}/{r['n_found']:<3} {r['recall']:>7.3f} "
            f"{r['precision']:>7.3f} {r['door_recall']:>7.3f} {r['door_precision']:>7.3f} "
            f"{seconds:>6.2f}")


def _header() -> str:
    return (f"{'grid':<14} {'tree':<5} {'rooms':>7} {'recall':>7} {'precis.':>7} "
            f"{'doors R':>7} {'doors P':>7} {'s':>6}")


def _mean(rows: list[dict[str, float]], tree: str) -> None:
    sel = [r for r in rows if r["tree"] == tree]
    if not sel:
        return
    m = {k: float(np.mean([r[k] for r in sel])) for k in
         ("recall", "precision", "door_recall", "door_precision")}
    print(f"{tree}: mean over {len(sel)} grids: room recall {m['recall']:.3f}, precision "
          f"{m['precision']:.3f}; doorway recall {m['door_recall']:.3f}, precision "
          f"{m['door_precision']:.3f}")


def raycast_grid(style: str, seed: int, folder: Path,
                 resolution: float) -> tuple[Path, np.ndarray, np.ndarray]:
    """Map_server file, truth labels and true doorways of a ray-cast plan, from ``folder``
    when it holds them, else cast and kept there."""
    from romap.grids.raycast_plan import raycast_plan  # noqa: PLC0415

    path, truth_path = folder / f"rc-{style}-{seed}.yaml", folder / f"rc-{style}-{seed}.npz"
    if not (path.exists() and truth_path.exists()):
        plan = generate_floorplan(style, seed, rotation=float(seed % 7) * 5.0)
        cast = raycast_plan(plan, seed, resolution)
        write_map_server(cast.grid, path)
        np.savez(truth_path, truth=cast.truth, doorways=cast.doorways)
    data = np.load(truth_path)
    return path, data["truth"], data["doorways"]


def run_raycast(args: argparse.Namespace, folder: Path) -> list[dict[str, float]]:
    cache = Path(args.cache) if args.cache else folder
    cache.mkdir(parents=True, exist_ok=True)
    rows = []
    for style in args.styles:
        for seed in args.seeds:
            path, truth, true_doors = raycast_grid(style, seed, cache, args.resolution)
            for tree, src in _trees(args):
                cells, doors, seconds, _ = extract(path, src)
                r = scores(truth, true_doors, cells, doors, args.resolution ** 2)
                rows.append({**r, "tree": tree})
                print(_line(f"rc-{style}-{seed}", tree, r, seconds), flush=True)
    return rows


def run_plans(args: argparse.Namespace, folder: Path) -> list[dict[str, float]]:
    rows = []
    for style in args.styles:
        for seed in args.seeds:
            plan = generate_floorplan(style, seed, rotation=float(seed % 7) * 5.0)
            for noise in (False,) if args.no_noise else (False, True):
                grid = render_floorplan(plan, args.resolution)
                truth = truth_labels(plan, grid)
                if noise:
                    grid = add_noise(grid, seed=int(plan.world.seed or 0))
                path = write_map_server(grid, folder / f"{plan.world.name}-{int(noise)}.yaml")
                true_doors = np.array([d.centre for d in plan.doorways])
                for tree, src in _trees(args):
                    cells, doors, seconds, _ = extract(path, src)
                    r = scores(truth, true_doors, cells, doors, args.resolution ** 2)
                    rows.append({**r, "tree": tree})
                    name = f"{plan.world.name}{'+n' if noise else ''}"
                    print(_line(name, tree, r, seconds), flush=True)
    return rows


def run_logs(args: argparse.Namespace, folder: Path) -> list[dict[str, float]]:
    from romap.grids.clean import clean_grid  # noqa: PLC0415
    from romap.grids.from_scans import RasterParams, rasterise_scans  # noqa: PLC0415
    from romap.grids.read import read_grid  # noqa: PLC0415
    from romap.grids.truth import (  # noqa: PLC0415
        grown_truth,
        read_room_truth,
        truth_cells,
        truth_doorways,
    )
    from romap.io.carmen import read_carmen  # noqa: PLC0415

    rows = []
    for name in args.logs:
        log = read_carmen(LOGS / f"{name}-corrected.log.gz")
        path = write_map_server(rasterise_scans(log, RasterParams(resolution=0.05)),
                                folder / f"{name}.yaml")
        grid = clean_grid(read_grid(path))  # as the grid path sees it
        labels = truth_cells(read_room_truth(TRUTH / f"{name}-rooms.json"), grid)
        drawn = grown_truth(labels, grid) >= 0
        true_doors = np.array(truth_doorways(labels, grid)).reshape(-1, 2)
        for tree, src in _trees(args):
            cells, doors, seconds, _ = extract(path, src)
            cells = np.where(drawn, cells, -1)
            rc = grid.cell_of(doors) if len(doors) else np.zeros((0, 2), dtype=int)
            inside = grid.inside(rc)
            keep = np.zeros(len(doors), dtype=bool)
            keep[inside] = drawn[rc[inside, 0], rc[inside, 1]]
            r = scores(labels, true_doors, cells, doors[keep], grid.resolution ** 2)
            rows.append({**r, "tree": tree})
            print(_line(name, tree, r, seconds) + f"  ({len(true_doors)} true doorways)",
                  flush=True)
    return rows


def _trees(args: argparse.Namespace) -> list[tuple[str, str | None]]:
    return ([("ref", args.ref_src)] if args.ref_src else []) + [("this", None)]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, nargs="+", default=[200, 201])
    parser.add_argument("--resolution", type=float, default=0.05)
    parser.add_argument("--no-noise", action="store_true", help="clean grids only")
    parser.add_argument("--logs", nargs="+", help="score ray-cast logs against hand truth")
    parser.add_argument("--ref-src", help="also run the region finding of this source tree")
    parser.add_argument("--styles", nargs="+", default=list(PLAN_STYLES), choices=PLAN_STYLES)
    parser.add_argument("--raycast", action="store_true",
                        help="plans scanned and ray-cast (a SLAM user's grid), not rendered")
    parser.add_argument("--cache", help="keep and reuse the ray-cast grids in this folder")
    parser.add_argument("--no-timing", action="store_true", help="skip the 1,000 x 1,000 grid")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        print(_header())
        if args.logs:
            rows = run_logs(args, folder)
        elif args.raycast:
            rows = run_raycast(args, folder)
        else:
            rows = run_plans(args, folder)
        for tree, _ in _trees(args):
            _mean(rows, tree)
        if args.logs or args.raycast or args.no_timing:
            return
        big = generate_floorplan("labs", 7, rotation=45.0)
        path = write_map_server(render_floorplan(big, 0.04), folder / "big.yaml")
        for tree, src in _trees(args):
            cells, _, seconds, segments = extract(path, src)
            side = round(float(np.sqrt(cells.size)))
            print(f"{tree}: timing: {cells.size:,} cells (about {side} x {side}), {segments} "
                  f"segments: {seconds:.2f} s from map_server file to regions and doorways")


if __name__ == "__main__":
    main()
