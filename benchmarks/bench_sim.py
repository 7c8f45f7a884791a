"""Speed of the simulator per style: world generation, ray casting, CARMEN writing, truth.

Usage: ``PYTHONPATH=src python benchmarks/bench_sim.py [--length M] [--repeat N]``.
"""

from __future__ import annotations

import argparse
import tempfile
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

from romap.segment_map import SegmentMap
from romap.sim import STYLES, assign_truth, generate_world, simulate_scans, write_carmen


def _best(fn: Callable[[], Any], repeat: int) -> tuple[float, Any]:
    best, out = float("inf"), None
    for _ in range(repeat):
        start = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - start)
    return best, out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--length", type=float, default=30.0, help="hallway length, metres")
    parser.add_argument("--repeat", type=int, default=3, help="runs per stage, best is shown")
    args = parser.parse_args()
    print(f"{'style':<11} {'surfaces':>8} {'scans':>6} {'generate s':>10} {'cast s':>7} "
          f"{'rays/s':>10} {'write s':>8} {'truth s':>8}")
    with tempfile.TemporaryDirectory() as tmp:
        for style in STYLES:
            t_gen, world = _best(lambda s=style: generate_world(
                s, seed=0, hallway_length=(args.length, args.length)), args.repeat)
            t_cast, sim = _best(lambda w=world: simulate_scans(w, seed=0), args.repeat)
            path = Path(tmp) / f"{style}.log.gz"
            t_write, _ = _best(lambda s=sim, p=path: write_carmen(s.log, p), args.repeat)
            surf = sim.surfaces
            seg_map = SegmentMap.from_arrays(surf.starts, surf.ends)  # every surface a segment
            t_truth, _ = _best(lambda m=seg_map, w=world: assign_truth(m, w), args.repeat)
            rays = sim.log.beam_ranges.size
            print(f"{style:<11} {len(surf):>8} {len(sim.log):>6} {t_gen:>10.3f} {t_cast:>7.3f} "
                  f"{rays / t_cast:>10.0f} {t_write:>8.3f} {t_truth:>8.3f}")


if __name__ == "__main__":
    main()
