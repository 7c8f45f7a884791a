"""``romap batch`` overhead: N simulated logs serial, on the local pool and on a Dask
LocalCluster (not a test; prints a table and a JSON last line).

Usage: ``python benchmarks/bench_batch.py [--logs 10] [--jobs 2]``. The logs are the tests'
ray-cast corridor (``tests/scans/raycast.py``), written once into a temporary folder; pictures
are off so the figures are mapping plus scheduling. Overhead per log is a scheduler's wall time
minus the serial wall time divided by the jobs, over the number of logs.
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path[:0] = [str(ROOT / "src"), str(ROOT)]

from tests.scans.raycast import write_flaser  # noqa: E402
from tests.test_pipeline import corridor_log  # noqa: E402

from romap.batch import LogJob, run_batch  # noqa: E402


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--logs", type=int, default=10)
    parser.add_argument("--jobs", type=int, default=2)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory(prefix="romap-bench-batch-") as scratch:
        tmp = Path(scratch)
        source = tmp / "corridor.log.gz"
        write_flaser(corridor_log(), source)
        logs = [str(source)] * args.logs  # distinct folders: corridor, corridor-2, ...
        template = LogJob("", "", pictures="none")
        run_batch(logs[:1], tmp / "warm", template=template)  # numba cache, imports
        times = {}
        for name, options in (("serial", {"jobs": 1}), ("local pool", {"jobs": args.jobs}),
                              ("dask LocalCluster", {"jobs": args.jobs, "scheduler": "local"})):
            start = time.perf_counter()
            records = run_batch(logs, tmp / name.replace(" ", "_"), template=template, **options)
            times[name] = time.perf_counter() - start
            assert all(r["status"] == "ok" for r in records), records
        serial = times["serial"]
        print(f"{args.logs} logs, {args.jobs} jobs (pictures off)")
        out = {"logs": args.logs, "jobs": args.jobs}
        for name, wall in times.items():
            ideal = serial if name == "serial" else serial / args.jobs
            overhead = (wall - ideal) / args.logs
            print(f"  {name:18s} {wall:7.2f} s  speed-up {serial / wall:4.2f}x  "
                  f"overhead {overhead:+.2f} s/log")
            out[name.replace(" ", "_")] = {"seconds": round(wall, 2),
                                           "overhead_s_per_log": round(overhead, 3)}
        print(json.dumps(out))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
