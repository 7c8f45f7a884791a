"""Where a fuzz input's time goes, per reader: generation, the reader, temporary files, the CLI.

Usage: ``PYTHONPATH=src:. python benchmarks/fuzz_cost.py [--inputs 200] [--readers .map,grid]``

For every reader's first target (``tests/fuzz/targets.py``) it draws ``--inputs`` inputs and
reports CPU milliseconds per input (``time.process_time``, so the load of a shared machine
counts less than in wall time) for:

- ``generate``: hypothesis drawing the inputs, the reader not called (search phases only);
- ``reader``: the reader on the same inputs, called directly on one reused file;
- ``+tmpdir``: the extra cost of a fresh ``TemporaryDirectory`` per input (the old tests);
- ``old strategy`` (``.map`` only): the edit list drawn as hypothesis values, as the old tests
  did, instead of one byte string decoded into edits;
- ``CLI``: ``python -m romap stats FILE`` in a subprocess (``.map`` only; wall ms, the child's
  start-up included), the cost per input of fuzzing through the command line;
- ``shrink``: seconds to find and shrink one planted failure in the ``.map`` target.
"""

from __future__ import annotations

import argparse
import contextlib
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path[:0] = [str(ROOT / "src"), str(ROOT)]

from hypothesis import HealthCheck, Phase, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402
from tests.fuzz.harness import Target, run_target  # noqa: E402
from tests.fuzz.targets import readers  # noqa: E402

FAST = settings(deadline=None, database=None, phases=(Phase.explicit, Phase.generate),
                suppress_health_check=list(HealthCheck))


def _draw(strategy: st.SearchStrategy, n: int) -> tuple[list, float]:
    """``n`` inputs of ``strategy`` and the CPU seconds hypothesis took to make them."""
    drawn: list = []

    def keep(value: object) -> None:
        drawn.append(value)

    start = time.process_time()
    settings(FAST, max_examples=n)(given(strategy)(keep))()
    return drawn, time.process_time() - start


def _cpu(fn, items: list) -> float:
    start = time.process_time()
    for item in items:
        with contextlib.suppress(Exception):  # timing only; the fuzz run judges outcomes
            fn(item)
    return time.process_time() - start


def _tmpdir_cost(items: list) -> float:
    def fresh(data: bytes) -> None:
        with tempfile.TemporaryDirectory() as folder:
            (Path(folder) / "m.map").write_bytes(data)
    return _cpu(fresh, items)


def _old_strategy() -> st.SearchStrategy:
    piece = st.sampled_from([b"1", b" ", b"("]) | st.binary(max_size=4)
    return st.lists(st.tuples(st.integers(0, 4000), st.integers(0, 8), piece), min_size=1,
                    max_size=4)


def _cli_ms(items: list, scratch: Path, n: int = 8) -> float:
    env = {**os.environ, "PYTHONPATH": str(ROOT / "src")}
    path = scratch / "cli.map"
    start = time.perf_counter()
    for data in items[:n]:
        path.write_bytes(data)
        subprocess.run([sys.executable, "-m", "romap", "stats", str(path)], env=env,
                       capture_output=True, check=False)
    return 1000 * (time.perf_counter() - start) / min(n, len(items))


def _shrink_seconds(target: Target) -> tuple[float, str]:
    def planted(data: bytes) -> None:
        if b"nan" in data:  # one of the hostile pieces an edit may insert
            raise ValueError("planted failure")
        target.feed(data)
    start = time.perf_counter()
    tally = run_target(Target("planted", target.strategy, planted), 2000, run_seed=3)
    found = f"{tally.failures[0]['input'][:120]} after {tally.inputs} inputs" if tally.failures \
        else "not found"
    return time.perf_counter() - start, found


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--inputs", type=int, default=200)
    parser.add_argument("--readers", default="")
    args = parser.parse_args()
    builders = readers()
    names = [n for n in args.readers.split(",") if n] or list(builders)
    print("| reader | first target | generate ms | reader ms | +tmpdir ms |")
    print("| --- | --- | --- | --- | --- |")
    with tempfile.TemporaryDirectory(prefix="romap-fuzz-cost-") as folder:
        for name in names:
            scratch = Path(folder) / name.strip(".")
            scratch.mkdir()
            target = builders[name](scratch)[0]
            items, gen = _draw(target.strategy, args.inputs)
            read = _cpu(target.feed, items)
            tmp = _tmpdir_cost(items) if isinstance(items[0], bytes) else float("nan")
            k = 1000 / len(items)
            print(f"| {name} | {target.name} | {gen * k:.2f} | {read * k:.2f} | {tmp * k:.2f} |",
                  flush=True)
            if name == ".map":
                _, old = _draw(_old_strategy(), args.inputs)
                cli = _cli_ms(items, scratch)
                shrink, example = _shrink_seconds(target)
    if ".map" in names:
        print(f"\n.map: old strategy (edit list as hypothesis values) {old * k:.2f} ms per input "
              f"to generate; CLI subprocess {cli:.0f} ms (wall) per input; a planted failure "
              f"found and shrunk in {shrink:.1f} s to {example}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
