"""Reading speed of the CARMEN reader on the shared logs: prints seconds and scans/s per log.

Usage: ``PYTHONPATH=src python benchmarks/bench_readers.py [--repeat N] [LOG ...]``; without
LOG, every ``*.log.gz`` under ``../shared/data/radish-logs`` beside the repository.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

from romap.io.carmen import read_carmen

LOGS_DIR = Path(__file__).resolve().parents[1].parent / "shared" / "data" / "radish-logs"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("logs", nargs="*", type=Path)
    parser.add_argument("--repeat", type=int, default=3, help="runs per log, best is shown")
    args = parser.parse_args()
    logs = args.logs or sorted(LOGS_DIR.glob("*/*.log.gz"))
    print(f"{'log':<34} {'scans':>6} {'beams':>5} {'best s':>7} {'scans/s':>9}")
    for path in logs:
        best = float("inf")
        for _ in range(args.repeat):
            start = time.perf_counter()
            log = read_carmen(path)
            best = min(best, time.perf_counter() - start)
        print(f"{path.name:<34} {len(log):>6} {log.ranges.shape[1]:>5} {best:>7.3f} "
              f"{len(log) / best:>9.0f}")


if __name__ == "__main__":
    main()
