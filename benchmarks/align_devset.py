"""Development set for the aligner (issue 9): drifted simulated buildings with exact truth.

Every change to the aligner's parameters or methods is chosen here, never on the six shared
drifted logs (``bench_align.py`` is the test, run once before and once after). Each case is a
simulated ``building`` floor (corridors at T and L junctions, a wide hall the robot circles, the
way back: loop closures) with exact poses, its odometry drifted exactly as the benchmark drifts
the shared logs (``romap.align.drift.DriftParams``: 2% scale, 0.5 degree/m, per-step noise) but
with the drift seed equal to the world seed. Scans every ``--spacing`` metres (1.0: as sparse as
csail and freiburg-101; 0.3: as dense as the others). ``--shared`` adds shared corrected logs
drifted with another seed than the benchmark's 0 (``--drift-seed``, default 1): the same
buildings as the test, so they only check that a change found on the simulated floors does not
hurt real scans; they never choose a change alone. Reported per case and variant: ATE RMSE
against the simulator's truth after the best rigid fit, CPU seconds per 2,000 scans. Usage:

    PYTHONPATH=src python benchmarks/align_devset.py [--seeds 700 701 ...] [--spacing 1.0 0.3]
        [--variants default ...] [--shared csail freiburg-101 --drift-seed 1]
"""

from __future__ import annotations

import argparse
import os
import time
from collections.abc import Callable
from dataclasses import replace
from pathlib import Path

import numpy as np

from romap.align import AlignParams, align_log
from romap.align._backend import require_slam
from romap.align.drift import DriftParams, drift_log
from romap.align.evaluate import ate_rmse
from romap.io.logs import read_log
from romap.scan_log import ScanLog
from romap.sim import Scanner, generate_world, simulate_scans

LOGS = Path(__file__).resolve().parents[1].parent / "shared" / "data" / "radish-logs"

#: Candidate changes, each a function of the defaults; written down before their runs.
VARIANTS: dict[str, Callable[[AlignParams], AlignParams]] = {
    "default": lambda p: p,
    # adopted 21:53 UTC by the speed rule, reverted 22:30 (docs/alignment.md)
    "tracking-0.1": lambda p: replace(
        p, tracking_registration=replace(p.tracking_registration, resolution=0.1)),
    "wide-3": lambda p: replace(p, loops=replace(p.loops, wide_starts=3)),
    "confirm-dense": lambda p: replace(
        p, loops=replace(p.loops, confirm_stride=1.5, confirm_per_query=2)),
    "rounds-3": lambda p: replace(p, rounds=3),
}


def shared_case(name: str, drift_seed: int) -> tuple[ScanLog, np.ndarray]:
    """A shared corrected log drifted with ``drift_seed`` and its corrected laser poses."""
    log = read_log(LOGS / "corrected" / f"{name}-corrected.log.gz")
    return drift_log(log, DriftParams(seed=drift_seed)), log.laser_poses


def case(seed: int, spacing: float) -> tuple[ScanLog, np.ndarray]:
    """A drifted simulated building log and its true laser poses."""
    world = generate_world("building", seed=seed)
    scanner = Scanner(scan_spacing=spacing, pose_sigma=0.0, heading_sigma_deg=0.0,
                      max_range=30.0)
    simulated = simulate_scans(world, scanner, seed=seed)
    truth = simulated.log.laser_poses
    return drift_log(simulated.log, DriftParams(seed=seed)), truth


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", nargs="*", type=int, default=[700, 701, 702, 703])
    parser.add_argument("--spacing", nargs="*", type=float, default=[1.0, 0.3])
    parser.add_argument("--variants", nargs="*", default=["default"], choices=sorted(VARIANTS))
    parser.add_argument("--shared", nargs="*", default=[],
                        help="shared corrected logs to add, drifted with --drift-seed")
    parser.add_argument("--drift-seed", type=int, default=1)
    args = parser.parse_args()
    if args.drift_seed == 0 and args.shared:
        parser.error("drift seed 0 is bench_align.py's test set, not development data")
    require_slam()  # import small_gicp and gtsam before any timing
    print(f"# {os.cpu_count()} cores, load average at start {os.getloadavg()[0]:.1f}")
    print("| case | scans | variant | ATE before (m) | ATE after (m) | CPU s per 2,000 scans |")
    print("|---|---|---|---|---|---|")
    totals: dict[str, list[float]] = {v: [] for v in args.variants}
    cases = [(f"building-{seed} @ {spacing:g} m", lambda s=seed, d=spacing: case(s, d))
             for spacing in args.spacing for seed in args.seeds]
    cases += [(f"{name} drift seed {args.drift_seed}",
               lambda n=name: shared_case(n, args.drift_seed)) for name in args.shared]
    for label, make in cases:
        log, truth = make()
        for name in args.variants:
            params = VARIANTS[name](AlignParams())
            start = time.process_time()
            result = align_log(log, params)
            seconds = time.process_time() - start
            ate = ate_rmse(result.log.laser_poses, truth)
            totals[name].append(ate)
            print(f"| {label} | {len(log)} | {name} | "
                  f"{ate_rmse(log.laser_poses, truth):.2f} | {ate:.3f} | "
                  f"{2000 * seconds / len(log):.0f} |", flush=True)
    for name, ates in totals.items():
        print(f"# {name}: mean ATE {np.mean(ates):.4f} m, worst {np.max(ates):.4f} m "
              f"over {len(ates)} cases")


if __name__ == "__main__":
    main()
