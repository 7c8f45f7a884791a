"""Benchmark: gzipped CARMEN log -> fused segment map with regions, per stage.

Usage: ``python benchmarks/bench_extract.py [LOG] [--repeat N]`` (default: the shared Freiburg
079 log, 4,791 scans of 360 beams). Prints seconds and scans per second for each stage, best of
N runs after one warm-up run (which also compiles or loads the cached numba kernels). The
pipeline's region stages (``raster``: scans ray-cast to a grid, ``regions``: find_regions) are
timed beside round one's ``hallways`` stage (hallway detection alone), and the ratio of the
pipeline's time today (read + extract + fuse + raster + regions) to round one's (read +
extract + fuse + hallways) is printed, both from the same runs.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

from romap.grids.from_scans import rasterise_scans
from romap.hallways.detect import assign_hallways, detect_hallways
from romap.io.carmen import read_carmen
from romap.pipeline import trajectory_of
from romap.regions import find_regions
from romap.scans.extract import extract_lines
from romap.scans.fusion import fuse_lines

DEFAULT_LOG = (Path(__file__).resolve().parents[1].parent / "shared" / "data" / "radish-logs"
               / "corrected" / "freiburg-079-corrected.log.gz")


def run_once(path: Path) -> dict[str, float]:
    times: dict[str, float] = {}
    t = time.perf_counter()
    log = read_carmen(path)
    times["read"] = time.perf_counter() - t
    t = time.perf_counter()
    lines = extract_lines(log)
    times["extract"] = time.perf_counter() - t
    t = time.perf_counter()
    seg_map = fuse_lines(lines)
    times["fuse"] = time.perf_counter() - t
    t = time.perf_counter()
    hallways = assign_hallways(seg_map, detect_hallways(seg_map, trajectory_of(log)))
    times["hallways"] = time.perf_counter() - t
    t = time.perf_counter()
    grid = rasterise_scans(log)
    times["raster"] = time.perf_counter() - t
    t = time.perf_counter()
    found = find_regions(grid, seg_map, trajectory_of(log))
    times["regions"] = time.perf_counter() - t
    times["n_regions"] = len(found.regions)
    times["n_region_hallways"] = len(found.seg_map.hallway_ids)
    times["scans"] = len(log)
    times["lines"] = len(lines)
    times["segments"] = len(seg_map)
    times["n_hallways"] = len(hallways.hallway_ids)
    return times


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("log", nargs="?", default=str(DEFAULT_LOG))
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    t = time.perf_counter()
    first = run_once(Path(args.log))
    print(f"first run (incl. numba compile/cache load): {time.perf_counter() - t:.2f} s")
    runs = [run_once(Path(args.log)) for _ in range(args.repeat)]
    stages = ("read", "extract", "fuse", "hallways", "raster", "regions")
    best = {s: min(r[s] for r in runs) for s in stages}
    n = first["scans"]
    print(f"{Path(args.log).name}: {n:.0f} scans -> {first['lines']:.0f} scan lines -> "
          f"{first['segments']:.0f} segments; round one: {first['n_hallways']:.0f} hallways; "
          f"regions: {first['n_regions']:.0f} ({first['n_region_hallways']:.0f} hallways)")
    for s in stages:
        print(f"  {s:9s} {best[s]:6.3f} s  {n / best[s]:10.0f} scans/s")
    common = best["read"] + best["extract"] + best["fuse"]
    before = common + best["hallways"]
    now = common + best["raster"] + best["regions"]
    print(f"  {'round one':9s} {before:6.3f} s  {n / before:10.0f} scans/s")
    print(f"  {'today':9s} {now:6.3f} s  {n / now:10.0f} scans/s")
    print(f"  today / round one: {now / before:.2f}x")


if __name__ == "__main__":
    main()
