"""The nightly fuzz run: every reader in its own worker process until it has read N inputs.

Usage::

    PYTHONPATH=src python benchmarks/fuzz_nightly.py [--inputs 100000] [--readers .map,carmen]
        [--seed 0] [--chunk 5000] [--time-limit 10] [--memory-gib 4] [--stop-at 23:05]
        [--max-seconds S] [--out fuzz-nightly.json]

Readers run one after another (one fuzz process at a time), each in a worker under an
address-space limit (``RLIMIT_AS``, so a reader that asks for too much memory fails with
``MemoryError`` instead of swapping the machine); its peak resident set is the worker's
``ru_maxrss`` from ``os.wait4``. A worker feeds its reader's targets (``tests/fuzz/targets.py``)
in rounds of ``--chunk`` inputs per target, with hypothesis seed ``seed * 1000 + round``, until
the inputs it counted reach ``--inputs``. Each input has ``--time-limit`` seconds (a hang is
reported with its input). The JSON result is rewritten after every round, so a run stopped
with SIGINT, by ``--stop-at`` (UTC, HH:MM) or by ``--max-seconds`` (per reader, then the next
reader starts) keeps what it counted.
"""

from __future__ import annotations

import argparse
import datetime as dt
import json
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path[:0] = [str(ROOT / "src"), str(ROOT)]


def _stop_at(text: str | None) -> float | None:
    """``time.monotonic()`` value of the next HH:MM UTC (None: no stop)."""
    if not text:
        return None
    now = dt.datetime.now(dt.UTC)
    hour, minute = map(int, text.split(":"))
    at = now.replace(hour=hour, minute=minute, second=0, microsecond=0)
    return time.monotonic() + (at - now).total_seconds()


def _write(path: Path, result: dict) -> None:
    tmp = path.with_name(f".{path.name}.tmp")
    tmp.write_text(json.dumps(result, indent=1) + "\n")
    tmp.replace(path)


def worker(args: argparse.Namespace) -> int:
    """Feed one reader's targets until ``--inputs``; write the tally to ``--out``."""
    limit = int(args.memory_gib * 2**30)
    resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
    from tests.fuzz.harness import StopFuzzing, Tally, run_target  # noqa: PLC0415
    from tests.fuzz.targets import readers  # noqa: PLC0415

    stop_at = _stop_at(args.stop_at)
    if args.max_seconds:
        own = time.monotonic() + args.max_seconds
        stop_at = own if stop_at is None else min(stop_at, own)
    out = Path(args.out)
    with tempfile.TemporaryDirectory(prefix="romap-fuzz-") as scratch:
        targets = readers()[args.worker](Path(scratch))
        tallies = {t.name: Tally() for t in targets}
        result = {"reader": args.worker, "seed": args.seed, "stopped": False, "rounds": 0}

        def save() -> None:
            result["targets"] = {name: {k: v for k, v in vars(t).items() if k != "last"}
                                 for name, t in tallies.items()}
            result["inputs"] = sum(t.inputs for t in tallies.values())
            _write(out, result)

        try:
            while sum(t.inputs for t in tallies.values()) < args.inputs:
                left = args.inputs - sum(t.inputs for t in tallies.values())
                live = [t for t in targets if not tallies[t.name].failures]  # failed: shrunk
                if not live:
                    break
                each = max(1, min(args.chunk, -(-left // len(live))))
                for target in live:
                    run_target(target, each, run_seed=args.seed * 1000 + result["rounds"],
                               limit=args.time_limit, stop_at=stop_at,
                               tally=tallies[target.name])
                result["rounds"] += 1
                save()
                print(f"  {args.worker}: round {result['rounds']}, {result['inputs']:,} inputs",
                      file=sys.stderr, flush=True)
        except (StopFuzzing, KeyboardInterrupt):
            result["stopped"] = True
        save()
    return 0


def _run_reader(name: str, args: argparse.Namespace, folder: Path) -> dict:
    out = folder / f"{name.strip('.')}.json"
    cmd = [sys.executable, __file__, "--worker", name, "--out", str(out),
           "--inputs", str(args.inputs), "--seed", str(args.seed), "--chunk", str(args.chunk),
           "--time-limit", str(args.time_limit), "--memory-gib", str(args.memory_gib)]
    if args.stop_at:
        cmd += ["--stop-at", args.stop_at]
    if args.max_seconds:
        cmd += ["--max-seconds", str(args.max_seconds)]
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(ROOT / "src"), str(ROOT)])}
    start = time.perf_counter()
    child = subprocess.Popen(cmd, env=env)
    try:
        _, status, usage = os.wait4(child.pid, 0)
    except KeyboardInterrupt:  # the child got the SIGINT too and saves its tally
        _, status, usage = os.wait4(child.pid, 0)
    result = json.loads(out.read_text()) if out.is_file() else {"reader": name, "inputs": 0}
    result["exit"] = os.waitstatus_to_exitcode(status)
    result["peak_rss_mib"] = round(usage.ru_maxrss / 1024, 1)
    result["wall_seconds"] = round(time.perf_counter() - start, 1)
    result["cpu_seconds"] = round(usage.ru_utime + usage.ru_stime, 1)
    return result


def _commit() -> str:
    """The commit of the code under test (and whether files differ from it)."""
    def git(*words: str) -> str:
        done = subprocess.run(["git", "-C", str(ROOT), *words], capture_output=True, text=True,
                              check=False)
        return done.stdout.strip()
    return git("rev-parse", "--short", "HEAD") + (" (modified)" if git("status", "--porcelain",
                                                                       "src", "tests") else "")


def _summary(results: list[dict]) -> str:
    rows = ["| reader | targets | inputs | failures | hangs | peak RSS MiB | wall s | CPU s "
            "| inputs/CPU s | in reader |", "|" + " --- |" * 10]
    for r in results:
        targets = r.get("targets", {}).values()
        failures = [f for t in targets for f in t["failures"]]
        hangs = sum(f["error"].startswith("InputHangError") for f in failures)
        reader_s = sum(t["reader_seconds"] for t in targets)
        cpu = r["cpu_seconds"] or 1e-9
        rows.append(f"| {r['reader']} | {len(r.get('targets', {}))} | {r['inputs']:,} "
                    f"| {len(failures) - hangs} | {hangs} | {r['peak_rss_mib']} "
                    f"| {r['wall_seconds']} | {r['cpu_seconds']} | {r['inputs'] / cpu:.0f} "
                    f"| {reader_s / max(r['wall_seconds'], 1e-9):.0%} |")
    return "\n".join(rows)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--inputs", type=int, default=None,
                        help="inputs per reader (default: the nightly profile's max_examples)")
    parser.add_argument("--readers", default="", help="comma-separated reader names (all)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--chunk", type=int, default=5000, help="inputs per target and round")
    parser.add_argument("--time-limit", type=float, default=10.0, help="seconds per input")
    parser.add_argument("--memory-gib", type=float, default=4.0, help="RLIMIT_AS per worker")
    parser.add_argument("--stop-at", default=None, help="HH:MM UTC: stop, keep the counts")
    parser.add_argument("--max-seconds", type=float, default=None,
                        help="wall seconds per reader, then the next reader")
    parser.add_argument("--out", default="fuzz-nightly.json")
    parser.add_argument("--worker", default=None, help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.inputs is None:
        from tests.fuzzing import NIGHTLY_EXAMPLES  # noqa: PLC0415

        args.inputs = NIGHTLY_EXAMPLES
    if args.worker:
        return worker(args)
    from tests.fuzz.targets import readers  # noqa: PLC0415

    names = [n for n in args.readers.split(",") if n] or list(readers())
    results = []
    with tempfile.TemporaryDirectory(prefix="romap-fuzz-results-") as folder:
        for name in names:
            print(f"{name}: fuzzing up to {args.inputs:,} inputs", file=sys.stderr, flush=True)
            results.append(_run_reader(name, args, Path(folder)))
            _write(Path(args.out), {"seed": args.seed, "inputs_per_reader": args.inputs,
                                    "commit": _commit(), "readers": results})
            if args.stop_at and _stop_at(args.stop_at) <= time.monotonic():
                break
    print(_summary(results))
    failures = [f for r in results for t in r.get("targets", {}).values() for f in t["failures"]]
    for f in failures:
        print(f"\nFAIL {f['target']}: {f['error']}\n  at {f['where']}\n  input "
              f"{f.get('input', '')[:500]}\n{f['example']}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
