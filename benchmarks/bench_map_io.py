"""Time writing and reading a large segment map in each format (run: python benchmarks/...)."""

from __future__ import annotations

import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "src"))

from tests.io.random_maps import random_map

from romap.io import read_map, write_map


def main(n: int = 20000) -> None:
    """Print seconds per write and per read of an ``n``-segment map."""
    seg_map = random_map(0, n=n)
    with tempfile.TemporaryDirectory() as folder:
        for suffix in (".json", ".csv", ".map"):
            path = Path(folder) / f"m{suffix}"
            t0 = time.perf_counter()
            write_map(seg_map, path)
            t1 = time.perf_counter()
            read_map(path)
            t2 = time.perf_counter()
            size = path.stat().st_size / 1e6
            print(f"{suffix:5s} n={n}: write {t1 - t0:.3f} s, read {t2 - t1:.3f} s, {size:.1f} MB")


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 20000)
