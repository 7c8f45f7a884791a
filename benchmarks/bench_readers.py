"""Reading speed of the log readers: prints seconds and scans/s per log.

Usage: ``PYTHONPATH=src python benchmarks/bench_readers.py [--repeat N] [--rosbag SCANS]
[LOG ...]``; without LOG, every ``*.log.gz`` under ``../shared/data/radish-logs`` beside the
repository. Each CARMEN log is read twice in the same run, alternating: by the chunked parse of
FLASER/RLASER/ODOM lines (``_carmen_batch``, what romap does) and line by line (the same reader
with the chunked path switched off, the reader before it); the ratio and a check that both gave
the same arrays bit for bit are printed. ``--rosbag SCANS`` also times synthetic ROS 1 and
ROS 2 bags of SCANS 720-beam scans with odometry and tf at the scan rate (written with the test
suite's bag writer).
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np

from romap.io import _carmen_batch
from romap.io.carmen import read_carmen
from romap.scan_log import ScanLog

REPO = Path(__file__).resolve().parents[1]
LOGS_DIR = REPO.parent / "shared" / "data" / "radish-logs"


def best_time(read: Callable[[], ScanLog], repeat: int) -> tuple[ScanLog, float]:
    best, log = float("inf"), None
    for _ in range(repeat):
        start = time.perf_counter()
        log = read()
        best = min(best, time.perf_counter() - start)
    assert log is not None
    return log, best


def row(name: str, log: ScanLog, seconds: float, end: str = "\n") -> None:
    print(f"{name:<34} {len(log):>6} {int(log.widths.max()) if len(log) else 0:>5} "
          f"{seconds:>7.3f} {len(log) / seconds:>9.0f}", end=end)


def compare_parsers(path: Path, repeat: int,
                    ) -> tuple[tuple[ScanLog, float], tuple[ScanLog, float]]:
    """Best times of the chunked and the per-line parse of ``path``, runs alternating."""
    best = [float("inf"), float("inf")]
    logs: list[ScanLog | None] = [None, None]
    for _ in range(repeat):
        for k, chunked in enumerate((True, False)):
            saved = _carmen_batch._fast
            if not chunked:
                _carmen_batch._fast = lambda *args: False  # every line the per-line way
            try:
                start = time.perf_counter()
                logs[k] = read_carmen(path)
                best[k] = min(best[k], time.perf_counter() - start)
            finally:
                _carmen_batch._fast = saved
    assert logs[0] is not None and logs[1] is not None
    return (logs[0], best[0]), (logs[1], best[1])


def bench_rosbags(scans: int, repeat: int) -> None:
    sys.path.insert(0, str(REPO))
    from tests.io.test_rosbag import Bag, base  # noqa: PLC0415

    from romap.io.rosbag import read_rosbag  # noqa: PLC0415 (optional extra)

    ranges = list(np.linspace(1.0, 10.0, 720))
    with tempfile.TemporaryDirectory() as tmp:
        for ros in (1, 2):
            path = Path(tmp) / ("bench.bag" if ros == 1 else "bench_bag")
            bag = Bag(path, ros)
            bag.tf("/tf_static", 0.0, [("base_link", "laser", (0.2, 0.0, 0.0))])
            for k in range(scans):
                t = k * 0.1
                bag.odom("/odom", t, base(t))
                bag.tf("/tf", t, [("odom", "base_link", base(t))])
                bag.scan("/scan", t + 0.05, ranges=ranges)
            bag.close()
            for label, kwargs in (("odom", {"odom_topic": "/odom"}), ("tf", {"use_tf": True})):
                log, seconds = best_time(lambda kw=kwargs, p=path: read_rosbag(p, **kw), repeat)
                row(f"synthetic ROS {ros} bag, poses {label}", log, seconds)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("logs", nargs="*", type=Path)
    parser.add_argument("--repeat", type=int, default=3, help="runs per log, best is shown")
    parser.add_argument("--rosbag", type=int, default=0, metavar="SCANS",
                        help="also time synthetic bags of this many scans (0: no)")
    args = parser.parse_args()
    logs = args.logs or sorted(LOGS_DIR.glob("*/*.log.gz"))
    print(f"{'log':<34} {'scans':>6} {'beams':>5} {'best s':>7} {'scans/s':>9} "
          f"{'per-line s':>10} {'ratio':>6} same")
    total = [0.0, 0.0]
    for path in logs:
        (log, seconds), (slow, per_line) = compare_parsers(path, args.repeat)
        total[0] += seconds
        total[1] += per_line
        row(path.name, log, seconds, end="")
        same = all(getattr(log, f).tobytes() == getattr(slow, f).tobytes()
                   for f in ("beam_ranges", "beam_angles", "offsets", "laser_poses", "odometry"))
        print(f" {per_line:>10.3f} {per_line / seconds:>5.2f}x {same}")
    if logs:
        print(f"{'all logs':<48} {total[0]:>7.3f} {'':>9} {total[1]:>10.3f} "
              f"{total[1] / total[0]:>5.2f}x")
    if args.rosbag:
        bench_rosbags(args.rosbag, args.repeat)


if __name__ == "__main__":
    main()
