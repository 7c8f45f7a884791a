"""Benchmark: gzipped CARMEN log -> fused segment map with hallways, per stage.

Usage: ``python benchmarks/bench_extract.py [LOG] [--repeat N]`` (default: the shared Freiburg
079 log, 4,791 scans of 360 beams). Prints seconds and scans per second for each stage, best of
N runs after one warm-up run (which also compiles or loads the cached numba kernels).
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

from romap.hallways.detect import assign_hallways, detect_hallways
from romap.io.carmen import read_carmen
from romap.pipeline import trajectory_of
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
    seg_map = assign_hallways(seg_map, detect_hallways(seg_map, trajectory_of(log)))
    times["hallways"] = time.perf_counter() - t
    times["scans"] = len(log)
    times["lines"] = len(lines)
    times["segments"] = len(seg_map)
    times["n_hallways"] = len(seg_map.hallway_ids)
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
    stages = ("read", "extract", "fuse", "hallways")
    best = {s: min(r[s] for r in runs) for s in stages}
    n = first["scans"]
    print(f"{Path(args.log).name}: {n:.0f} scans -> {first['lines']:.0f} scan lines -> "
          f"{first['segments']:.0f} segments, {first['n_hallways']:.0f} hallways")
    for s in stages:
        print(f"  {s:9s} {best[s]:6.3f} s  {n / best[s]:10.0f} scans/s")
    total = sum(best.values())
    print(f"  {'total':9s} {total:6.3f} s  {n / total:10.0f} scans/s")


if __name__ == "__main__":
    main()
