"""Scan alignment accuracy and speed (issue 9): drifted copies of the shared corrected logs, and
the raw fr101 log against its corrected version.

Drift (fixed beforehand, ``romap.align.drift.DriftParams``): the corrected relative motions
integrated with a 2% translation scale error, 0.5 degree/m heading bias and per-step noise
(1 cm and 0.2 degree per metre, seed 0). The aligner's parameters are its defaults, the same
for every log. Reported per log: ATE RMSE after the best rigid fit (evo's APE convention), RPE
between consecutive scans, CPU seconds of ``align_log`` (the machine is shared: wall seconds
depend on the other users' load, CPU seconds hardly), CPU seconds per 2,000 scans, the
process's peak memory and the load average. Usage:

    PYTHONPATH=src python benchmarks/bench_align.py [--logs intel aces ...] [--no-raw]
"""

from __future__ import annotations

import argparse
import os
import resource
import sys
import time
from pathlib import Path

import numpy as np

from romap.align import align_log
from romap.align.drift import DriftParams, drift_log
from romap.align.evaluate import ate_rmse, rpe_rmse
from romap.io.logs import read_log

LOGS = Path(__file__).resolve().parents[1].parent / "shared" / "data" / "radish-logs"
CORRECTED = ("freiburg-101", "seattle", "csail", "aces", "intel", "freiburg-079")


def _row(name: str, scans: int, before: float, result_poses: np.ndarray, reference: np.ndarray,
         *, seconds: float, loops: str) -> str:
    """One table row; ``seconds`` are CPU seconds."""
    ate = ate_rmse(result_poses, reference)
    rpe_m, rpe_deg = rpe_rmse(result_poses, reference)
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    load = os.getloadavg()[0]
    return (f"| {name} | {scans} | {before:.2f} | {ate:.3f} | {rpe_m:.3f} / {rpe_deg:.2f} | "
            f"{seconds:.1f} | {2000 * seconds / scans:.0f} | {loops} | {peak:.0f} | {load:.1f} |")


def drifted(name: str) -> str:
    log = read_log(LOGS / "corrected" / f"{name}-corrected.log.gz")
    noisy = drift_log(log, DriftParams(seed=0))
    start = time.process_time()
    result = align_log(noisy)
    seconds = time.process_time() - start
    loops = f"{len(result.accepted_loops)}/{len(result.loops)}"
    return _row(f"{name} (drifted)", len(log), ate_rmse(noisy.laser_poses, log.laser_poses),
                result.log.laser_poses, log.laser_poses, seconds=seconds, loops=loops)


def raw_fr101() -> str:
    """Raw fr101 against the corrected log of the same run. The two logs time-stamp scans with
    different clocks (raw: IPC time, corrected: logger time, 251.0 s apart), so scans are
    associated by their identical range readings, which is exact."""
    raw = read_log(LOGS / "raw" / "fr101.carmen.log.gz")
    ref = read_log(LOGS / "corrected" / "freiburg-101-corrected.log.gz")
    start = time.process_time()
    result = align_log(raw)
    seconds = time.process_time() - start
    key = {np.nan_to_num(r, nan=-1.0).round(3).tobytes(): k for k, r in enumerate(raw.padded()[0])}
    pairs = [(key[np.nan_to_num(r, nan=-1.0).round(3).tobytes()], k)
             for k, r in enumerate(ref.padded()[0]) if np.nan_to_num(r, nan=-1.0).round(3).tobytes()
             in key]
    ours = np.array([i for i, _ in pairs])
    theirs = np.array([k for _, k in pairs])
    offset = float(np.median(raw.times[ours] - ref.times[theirs]))
    print(f"# fr101: {len(pairs)} of {len(ref)} corrected scans found in the raw log; clock "
          f"offset {offset:.2f} s", file=sys.stderr)
    loops = f"{len(result.accepted_loops)}/{len(result.loops)}"
    return _row(f"fr101 raw ({len(raw)} scans; {len(pairs)} compared)", len(raw),
                ate_rmse(raw.laser_poses[ours], ref.laser_poses[theirs]),
                result.log.laser_poses[ours], ref.laser_poses[theirs], seconds=seconds,
                loops=loops)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--logs", nargs="*", default=list(CORRECTED), choices=CORRECTED)
    parser.add_argument("--no-raw", action="store_true", help="skip raw fr101")
    args = parser.parse_args()
    print(f"# {os.cpu_count()} cores, load average at start {os.getloadavg()[0]:.1f}")
    print("| log | scans | ATE before (m) | ATE after (m) | RPE (m / deg) | CPU s | CPU s per "
          "2,000 scans | loops accepted/tried | peak RSS (MB) | load |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for name in args.logs:
        print(drifted(name), flush=True)
    if not args.no_raw:
        print(raw_fr101(), flush=True)


if __name__ == "__main__":
    main()
