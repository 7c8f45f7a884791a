"""Batch mapping: the same simulated logs serially, on the local pool and on a LocalCluster.

    python benchmarks/bench_batch.py [--logs 10] [--jobs 2]

Writes the logs once into a temporary folder, warms numba's cache with one log, then maps all
of them three ways and prints wall-clock seconds, seconds per log and the overhead per log of
each parallel way against serial (``(T_parallel * jobs - T_serial) / logs``: the CPU time a log
costs beyond its share of mapping). The maps of all three ways are compared byte for byte.
Not a test: numbers depend on the machine and on what else it runs.
"""

from __future__ import annotations

import argparse
import os
import platform
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from tests.batch.helpers import write_sim_log

from romap.batch import run_batch


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--logs", type=int, default=10)
    parser.add_argument("--jobs", type=int, default=2)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        base = Path(tmp)
        logs = [str(write_sim_log(base / f"log{k}", seed=k)) for k in range(args.logs)]
        run_batch(logs[:1], base / "warm")  # numba cache, model file, imports
        timings = {}
        for name, kwargs in (("serial", {"jobs": 1}),
                             ("local pool", {"jobs": args.jobs}),
                             ("Dask LocalCluster", {"jobs": args.jobs, "scheduler": "local"})):
            start = time.perf_counter()
            result = run_batch(logs, base / name.replace(" ", "_"), **kwargs)
            timings[name] = (time.perf_counter() - start, result)
            assert result.failed == 0, [o.error for o in result.outcomes if o.error]
        ref = timings["serial"][1]
        for name, (_, result) in timings.items():
            for a, b in zip(result.outcomes, ref.outcomes, strict=True):
                same = (Path(a.out_dir) / "map.json").read_bytes() == \
                    (Path(b.out_dir) / "map.json").read_bytes()
                assert same, f"{name}: {a.log} differs from serial"
    serial = timings["serial"][0]
    cpu = platform.processor() or platform.machine()
    print(f"{args.logs} simulated logs, --jobs {args.jobs}, {cpu}, {os.cpu_count()} cores"
          f", load average {os.getloadavg()[0]:.1f} at the end")
    print("| way | seconds | s/log | speed-up | overhead per log (CPU s) |")
    print("| --- | --- | --- | --- | --- |")
    for name, (seconds, _) in timings.items():
        jobs = 1 if name == "serial" else args.jobs
        overhead = (seconds * jobs - serial) / args.logs
        print(f"| {name} | {seconds:.1f} | {seconds / args.logs:.2f} | {serial / seconds:.2f}x | "
              f"{overhead:+.2f} |")
    print("maps identical across the three ways: yes")


if __name__ == "__main__":
    main()
