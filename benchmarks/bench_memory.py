"""Peak memory of ``romap`` verbs on the shared logs and on hostile inputs (issue 15, section 2).

Usage: ``PYTHONPATH=src python benchmarks/bench_memory.py [--all] [--limit-gib 6]``.

Each case runs ``python -m romap VERB ...`` in its own subprocess under ``resource`` limits
(address space ``--limit-gib``, 300 s of CPU) and reads that child's peak resident set from
``os.wait4``. Cases: ``extract`` of the largest corrected and the largest raw shared log,
``label`` of the paper's a.map (``--all``: ``extract`` of every shared log and ``map`` of two);
and the hostile inputs of issue 15: one ``FLASER 100000`` line among 20,000 one-beam lines
(read, not padded), a pose at 1e9 m (refused), a ``.gz`` that expands to one 3 GB line (refused
after at most ``MAX_LINE_CHARS`` characters), a ROS bag with a 3,000,000-beam LaserScan
(refused). A row prints the exit status, peak RSS, seconds and the first line of stderr.
"""

from __future__ import annotations

import argparse
import os
import resource
import subprocess
import sys
import tempfile
import time
import zlib
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
LOGS = REPO.parent / "shared" / "data" / "radish-logs"
GIB = 2**30


def _limits(limit_bytes: int) -> None:
    resource.setrlimit(resource.RLIMIT_AS, (limit_bytes, limit_bytes))
    resource.setrlimit(resource.RLIMIT_CPU, (300, 300))


def run_case(args: list[str], limit_gib: float) -> tuple[int, float, float, str]:
    """``(exit status, peak RSS MiB, seconds, first stderr line)`` of ``python -m romap ARGS``."""
    env = {**os.environ, "PYTHONPATH": str(REPO / "src")}
    start = time.perf_counter()
    with tempfile.TemporaryFile() as err:
        child = subprocess.Popen([sys.executable, "-m", "romap", *args], stdout=subprocess.DEVNULL,
                                 stderr=err, env=env,
                                 preexec_fn=lambda: _limits(int(limit_gib * GIB)))  # noqa: PLW1509 (no threads)
        _, status, usage = os.wait4(child.pid, 0)
        child.returncode = os.waitstatus_to_exitcode(status)
        err.seek(0)
        lines = [ln for ln in err.read().decode(errors="replace").splitlines()
                 if ln.strip() and "warning" not in ln]
    return child.returncode, usage.ru_maxrss / 1024, time.perf_counter() - start, (
        lines[0] if lines else "")


def _flaser(ranges: list[float], t: float, pose: tuple[float, float] = (1.0, 2.0)) -> str:
    body = " ".join(f"{r:.3f}" for r in ranges)
    x, y = pose
    return f"FLASER {len(ranges)} {body} {x} {y} 0.5 {x} {y} 0.5 {t} host {t}\n"


def hostile_inputs(folder: Path) -> dict[str, list[str]]:
    """The hostile cases: name -> romap arguments."""
    wide = folder / "one-wide-scan.log"
    with wide.open("w") as out:
        for k in range(20_000):
            out.write(_flaser([1.0 + (k % 7) / 10], float(k)))
        out.write(_flaser([2.0 + (b % 1000) / 1000 for b in range(100_000)], 20_000.0))
    far = folder / "far-pose.log"
    far.write_text("".join(_flaser([1.0, 2.0, 3.0], float(k), (1e9 if k == 5 else 1.0, 2.0))
                           for k in range(10)))
    long_line = folder / "long-line.log.gz"
    with long_line.open("wb") as raw:
        pack = zlib.compressobj(1, zlib.DEFLATED, 31)  # gzip container
        raw.write(pack.compress(b"FLASER 3 "))
        block = b"1" * (64 * 2**20)
        for _ in range(48):  # 3 GiB of digits, about 3 MB compressed
            raw.write(pack.compress(block))
        raw.write(pack.compress(b"\n") + pack.flush())
    cases = {"FLASER 100000 among 20,000 one-beam lines": ["extract", str(wide), "-q",
                                                            "--out", str(folder / "w.json")],
             "a pose at 1e9 m": ["extract", str(far), "-q", "--out", str(folder / "f.json")],
             f".gz of one 3 GiB line ({long_line.stat().st_size / 1e6:.1f} MB)":
                 ["extract", str(long_line), "-q", "--out", str(folder / "g.json")]}
    bag = _wide_bag(folder)
    if bag is not None:
        cases["LaserScan of 3,000,000 beams (ROS 1 bag)"] = ["extract", str(bag), "-q",
                                                             "--out", str(folder / "b.json")]
    return cases


def _wide_bag(folder: Path) -> Path | None:
    """A ROS 1 bag of odometry and one 3,000,000-beam scan (None without rosbags)."""
    sys.path.insert(0, str(REPO))
    try:
        from tests.io.test_rosbag import Bag, base  # noqa: PLC0415
    except ImportError:
        return None
    path = folder / "wide.bag"
    bag = Bag(path, 1)
    for k in range(3):
        bag.odom("/odom", float(k), base(float(k)))
    bag.scan("/scan", 1.0, ranges=[1.0] * 3_000_000)
    bag.close()
    return path


def shared_cases(folder: Path, every: bool) -> dict[str, list[str]]:
    """extract of two shared logs (``every``: all, and map of two small ones); label a.map."""
    cases = {}
    for log in sorted(LOGS.glob("*/*.log.gz")):
        if every or log.name in ("freiburg-079-corrected.log.gz", "fr101.carmen.log.gz"):
            cases[f"extract {log.name}"] = ["extract", str(log), "-q", "--out",
                                            str(folder / f"{log.name}.json")]
    if every:
        for name in ("csail-corrected", "freiburg-101-corrected"):
            cases[f"map {name}.log.gz"] = ["map", str(LOGS / "corrected" / f"{name}.log.gz"),
                                           "-q", "--pictures", "none", "--out",
                                           str(folder / f"map-{name}")]
    paper_map = LOGS.parent / "radish-segments" / "a.map"
    cases["label a.map"] = ["label", str(paper_map), "-q", "--out", str(folder / "a.json")]
    return cases


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--all", action="store_true",
                        help="extract every shared log and map two (several minutes)")
    parser.add_argument("--limit-gib", type=float, default=6.0,
                        help="address-space limit of each run (default: 6 GiB)")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        cases = {**(shared_cases(folder, args.all) if LOGS.is_dir() else {}),
                 **hostile_inputs(folder)}
        print(f"{'case':<46} {'exit':>4} {'peak MiB':>9} {'s':>6}  first stderr line")
        for name, romap_args in cases.items():
            status, peak, seconds, line = run_case(romap_args, args.limit_gib)
            print(f"{name:<46} {status:>4} {peak:>9.0f} {seconds:>6.1f}  {line[:90]}", flush=True)


if __name__ == "__main__":
    main()
