"""Where a first ``romap label`` spends its compile time (issue 13 item 5, issue 17 item 4).

Run from the repository root: ``python benchmarks/compile_profile.py [MAP] [--warm]``. Labels
``MAP`` (default l.map) in this process with numba's cache pointed at an empty temporary folder
(``--warm``: a folder filled by a first child process, so this run loads), listening to numba's
``numba:compile`` events, and prints per compiled function (and signature): seconds inside its
compile including nested compiles (inclusive), without them (exclusive), and, from the
overload's metadata, numba's own wall-clock timings of type inference, lowering (numba IR to
LLVM IR, then LLVM) and the time it held the LLVM lock; then the process's CPU seconds for the
imports, the compiles and the labelling. LLVM's optimisation and machine-code generation of a
function happen when its library is finalised, inside the ``native_lowering`` pass, so
"lowering" includes them.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
L_MAP = ROOT.parent / "shared" / "data" / "radish-segments" / "l.map"


def _label(map_path: Path, out: Path) -> None:
    from romap.cli import main  # noqa: PLC0415  (after NUMBA_CACHE_DIR is set)

    status = main(["label", str(map_path), "--out", str(out), "-q"])
    if status:
        raise SystemExit(f"romap label failed with status {status}")


def _pipeline_split(metadata: dict) -> tuple[float, float, float]:
    """(type inference, lowering, LLVM) wall seconds from numba's nopython pipeline timings
    and its ``llvm_lock`` timer (both include nested compiles of callees)."""
    times = metadata.get("pipeline_times", {}).get("nopython", {})
    infer = lower = 0.0
    for name, t in times.items():
        seconds = t.init + t.run + t.finalize
        if name.endswith("type_inference"):
            infer += seconds
        elif name.endswith("native_lowering"):
            lower += seconds
    return infer, lower, float(metadata.get("timers", {}).get("llvm_lock", 0.0))


def profile(map_path: Path) -> None:
    """Label ``map_path`` in this process and print the compile breakdown."""
    c0 = time.process_time()
    from numba.core import event  # noqa: PLC0415

    import romap.inference.kernel  # noqa: PLC0415  (the label path's kernels)
    import romap.labelling  # noqa: F401, PLC0415

    c_import = time.process_time() - c0
    records: list[dict] = []
    stack: list[dict] = []

    class Listener(event.Listener):
        def on_start(self, ev: event.Event) -> None:
            rec = {"disp": ev.data["dispatcher"], "depth": len(stack),
                   "t0": time.process_time(), "child": 0.0}
            stack.append(rec)

        def on_end(self, ev: event.Event) -> None:
            rec = stack.pop()
            rec["incl"] = time.process_time() - rec["t0"]
            if stack:
                stack[-1]["child"] += rec["incl"]
            records.append(rec)

    listener = Listener()
    event.register("numba:compile", listener)
    c1 = time.process_time()
    with tempfile.TemporaryDirectory() as tmp:
        _label(map_path, Path(tmp) / "out.json")
    c_label = time.process_time() - c1
    event.unregister("numba:compile", listener)
    print(f"{'function':48} {'incl s':>7} {'excl s':>7} {'infer':>6} {'lower':>6} {'llvm':>6}")
    for rec in sorted(records, key=lambda r: r["incl"] - r["child"], reverse=True):
        disp = rec["disp"]
        name = getattr(disp, "py_func", disp).__qualname__ if hasattr(disp, "py_func") else str(
            disp)
        module = getattr(getattr(disp, "py_func", None), "__module__", "")
        split = (0.0, 0.0, 0.0)
        overloads = getattr(disp, "overloads", {})
        for cres in overloads.values():
            if getattr(cres, "metadata", None):
                split = _pipeline_split(cres.metadata)
                break
        label = f"{module.removeprefix('romap.')}.{name}" if module else name
        print(f"{label[:48]:48} {rec['incl']:7.2f} {rec['incl'] - rec['child']:7.2f} "
              f"{split[0]:6.2f} {split[1]:6.2f} {split[2]:6.2f}")
    top = sum(r["incl"] for r in records if r["depth"] == 0)
    print(f"{len(records)} compilations; outermost compiles {top:.2f} s CPU")
    print(f"CPU: imports {c_import:.2f} s, label (compiles included) {c_label:.2f} s, "
          f"load average {os.getloadavg()[0]:.2f}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("map", nargs="?", type=Path, default=L_MAP)
    parser.add_argument("--warm", action="store_true", help="fill the cache in a child first")
    parser.add_argument("--cache-dir", type=Path, default=None, help=argparse.SUPPRESS)
    args = parser.parse_args()
    if not args.map.is_file():
        raise SystemExit(f"{args.map} is missing")
    if args.cache_dir is not None:
        os.environ["NUMBA_CACHE_DIR"] = str(args.cache_dir)
        profile(args.map)
        return
    with tempfile.TemporaryDirectory(prefix="romap-compile-") as cache:
        cmd = [sys.executable, __file__, str(args.map), "--cache-dir", cache]
        if args.warm:
            subprocess.run(cmd, check=True, capture_output=True)
        subprocess.run(cmd, check=True)


if __name__ == "__main__":
    main()
