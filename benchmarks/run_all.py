"""Every figure of the README's speed table, for this tree and a named commit, in the same run.

Usage (from the repository root)::

    python benchmarks/run_all.py [--ref main] [--repeat 3] [--only NAME ...] [--out FILE]

The reference commit (``--ref``, default ``main``; ``--ref none`` measures this tree alone) is
checked out with ``git worktree add --detach`` into a temporary folder, removed afterwards. Each
figure runs in fresh processes with ``PYTHONPATH`` set to one tree's ``src``, the two trees
alternating, ``--repeat`` times after one warm-up (which also fills each tree's numba cache);
the median is reported beside the minimum. Ratios are this tree's median over the reference's,
measured in the same run, so a busy machine slows both sides alike.

The table (markdown) is printed and, with ``--out``, written to a file. A figure more than 20%
slower than the reference (``--tolerance``) is reported as a regression and the exit status is
1. Figures a tree cannot run (a verb or API it does not have) show as ``n/a``.
"""

from __future__ import annotations

import argparse
import json
import os
import signal
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SHARED = ROOT.parent / "shared" / "data"
SEGMENTS = SHARED / "radish-segments"
DEFAULT_MODEL = ROOT / "src" / "romap" / "data" / "default_model.json"
FR079 = SHARED / "radish-logs" / "corrected" / "freiburg-079-corrected.log.gz"

#: Snippets timed inside one process (print the seconds of the timed part); ``{tree}`` and
#: ``{data}`` are filled in. They use only APIs that have been stable since round one.
_LABEL_ENV = """
import time
from romap.io.paper_format import read_paper_map
from romap.learning.defaults import default_model
from romap.pipeline import label_hallways
m = read_paper_map({data!r} + "/a.map"); lab = default_model(); label_hallways(m, lab)
t = time.perf_counter(); label_hallways(m, lab); print(time.perf_counter() - t)
"""
_GIBBS = """
import importlib.util, sys, time
sys.path.insert(0, {tree!r})
path = {tree!r} + "/benchmarks/bench_gibbs.py"
spec = importlib.util.spec_from_file_location("bench_gibbs", path)
bench = importlib.util.module_from_spec(spec); spec.loader.exec_module(bench)
import numpy as np
inst = bench.build_instances(bench.synthetic_map(np.random.default_rng(0), 100))[0]
wall, _ = bench.kernel_time(bench.pl_model("all"), inst, 1000, 3)
print(wall)
"""
#: The kernel on a real hallway with one model file for both trees (this tree's default model):
#: the largest hallway of l.map, 1,000 sweeps from random labels, seconds of the best of 5 runs.
_GIBBS_REAL = """
import time
import numpy as np
from romap.io.paper_format import read_paper_map
from romap.labeler import Labeler
from romap.model import build_instances
from romap.inference.kernel import KernelSweeper
model = Labeler.load({model!r})._fitted_model()
insts = [i for i in build_instances(read_paper_map({data!r} + "/l.map")) if i.hallway >= 0]
inst = max(insts, key=lambda i: i.n)
rng = np.random.default_rng(0)
labels, u = rng.integers(0, 3, inst.n), rng.random((1000, inst.n))
sweeper = KernelSweeper(model, inst)
sweeper(labels.copy(), u[:1])
best = 1e9
for _ in range(5):
    t = time.process_time(); sweeper(labels.copy(), u); best = min(best, time.process_time() - t)
print(best)
"""
_TRAIN = """
import time
from romap.io.paper_format import read_paper_map
from romap.labeler import Labeler
maps = [read_paper_map({data!r} + f"/{{e}}.map") for e in "lnu"]
Labeler("all").fit(maps)
t = time.perf_counter(); Labeler("all").fit(maps); print(time.perf_counter() - t)
"""
_EXTRACT = """
import time
from romap.pipeline import extract_map
t = time.perf_counter(); extract_map({log!r}); print(time.perf_counter() - t)
"""


@dataclass(frozen=True)
class Figure:
    """One figure of the table: a name, the README row it backs, and how to measure it in a
    tree (a whole command timed from outside, or a snippet printing its own seconds)."""

    name: str
    row: str
    command: Callable[[Path, Path], list[str]] | None = None
    snippet: str | None = None


def _romap(*args: str) -> Callable[[Path, Path], list[str]]:
    return lambda tree, tmp: [sys.executable, "-m", "romap", *(
        a.format(tmp=tmp, data=SEGMENTS) for a in args)]


FIGURES = (
    Figure("help", "`romap --help`, whole process", _romap("--help")),
    Figure("label_cli", "`romap label a.map`, whole process (warm numba cache)",
           _romap("label", "{data}/a.map", "--out", "{tmp}/a.json")),
    Figure("label_env", "label a shared environment (a.map, default model, in process)",
           snippet=_LABEL_ENV),
    Figure("gibbs_all", "1,000 Gibbs sweeps, 100-segment hallway, all features",
           snippet=_GIBBS),
    Figure("gibbs_real", "1,000 Gibbs sweeps, l.map's largest hallway (79 segments), this "
           "tree's default model in both trees, CPU", snippet=_GIBBS_REAL),
    Figure("train_pl", "train one fold (3 environments), pseudo-likelihood", snippet=_TRAIN),
    Figure("evaluate_j1", "`romap evaluate` (all features, no baselines), `--jobs 1`",
           _romap("evaluate", "{data}", "-q", "--features", "all", "--baselines", "--jobs", "1")),
    Figure("evaluate_j2", "`romap evaluate` (all features, no baselines), `--jobs 2`",
           _romap("evaluate", "{data}", "-q", "--features", "all", "--baselines", "--jobs", "2")),
    Figure("extract_fr079", "Freiburg 079, 4,791 scans, gzipped log to map with hallways",
           snippet=_EXTRACT),
)


def measure(figure: Figure, tree: Path, tmp: Path, timeout: float) -> float | None:
    """Seconds of one run of ``figure`` in ``tree``; None when the tree cannot run it."""
    env = {**os.environ, "PYTHONPATH": str(tree / "src"), "OPENBLAS_NUM_THREADS": "1"}
    if figure.snippet is not None:
        code = figure.snippet.format(tree=str(tree), data=str(SEGMENTS), log=str(FR079),
                                     model=str(DEFAULT_MODEL))
        cmd = [sys.executable, "-c", code]
    else:
        assert figure.command is not None
        cmd = figure.command(tree, tmp)
    start = time.perf_counter()
    try:
        done = subprocess.run(cmd, cwd=tmp, env=env, capture_output=True, text=True,
                              timeout=timeout, check=False)
    except subprocess.TimeoutExpired:
        return None
    wall = time.perf_counter() - start
    if done.returncode != 0:
        return None
    if figure.snippet is not None:
        return float(done.stdout.strip().splitlines()[-1])
    return wall


def checkout(ref: str, into: Path) -> Path:
    """``ref`` checked out (detached) in a new worktree under ``into``."""
    tree = into / "ref"
    subprocess.run(["git", "-C", str(ROOT), "worktree", "add", "--detach", "--quiet", str(tree),
                    ref], check=True)
    return tree


def _fmt(values: list[float]) -> str:
    if not values:
        return "n/a"
    med = statistics.median(values)
    unit, scale = ("ms", 1e3) if med < 1 else ("s", 1.0)
    return f"{med * scale:.3g} {unit} (min {min(values) * scale:.3g})"


def table(results: dict[str, dict[str, list[float]]], labels: list[str],
          tolerance: float) -> tuple[list[str], list[str]]:
    """Markdown rows and regression messages."""
    head = ["figure", *labels] + (["ratio"] if len(labels) == 2 else [])
    rows = ["| " + " | ".join(head) + " |", "|" + " --- |" * len(head)]
    regressions = []
    for figure in FIGURES:
        if figure.name not in results:
            continue
        runs = results[figure.name]
        cells = [figure.row, *(_fmt(runs[label]) for label in labels)]
        if len(labels) == 2:
            this, ref = (runs[label] for label in labels)
            if this and ref:
                ratio = statistics.median(this) / statistics.median(ref)
                cells.append(f"{ratio:.2f}x")
                if ratio > 1 + tolerance:
                    regressions.append(f"REGRESSION {figure.name}: {ratio:.2f}x the time of "
                                       f"{labels[1]} ({figure.row})")
            else:
                cells.append("n/a")
        rows.append("| " + " | ".join(cells) + " |")
    if "evaluate_j1" in results and "evaluate_j2" in results:
        for label in labels:
            one, two = results["evaluate_j1"][label], results["evaluate_j2"][label]
            if one and two:
                rows.append(f"\n`--jobs 2` speed-up ({label}): "
                            f"{statistics.median(one) / statistics.median(two):.2f}x")
    return rows, regressions


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--ref", default="main", help="commit to compare with; 'none': no "
                        "comparison")
    parser.add_argument("--repeat", type=int, default=3, help="timed runs per figure and tree")
    parser.add_argument("--only", nargs="+", choices=[f.name for f in FIGURES], default=None,
                        help="measure only these figures")
    parser.add_argument("--out", default=None, help="also write the markdown table here")
    parser.add_argument("--tolerance", type=float, default=0.2,
                        help="slow-down over the reference reported as a regression")
    parser.add_argument("--timeout", type=float, default=600.0, help="seconds per run")
    args = parser.parse_args()
    # killed (SIGTERM, e.g. by a timeout): unwind, so the running child is killed and the
    # reference worktree removed
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(143))
    chosen = [f for f in FIGURES if args.only is None or f.name in args.only]
    with tempfile.TemporaryDirectory(prefix="romap-bench-") as scratch:
        tmp = Path(scratch)
        trees = {"this tree": ROOT}
        if args.ref != "none":
            trees[args.ref] = checkout(args.ref, tmp)
        try:
            results = run(chosen, trees, tmp, args.repeat, args.timeout)
        finally:
            if args.ref != "none":
                subprocess.run(["git", "-C", str(ROOT), "worktree", "remove", "--force",
                                str(trees[args.ref])], check=False)
    rows, regressions = table(results, list(trees), args.tolerance)
    text = "\n".join(rows) + "\n"
    print(text)
    print(json.dumps(results, separators=(",", ":")))
    if args.out:
        out = Path(args.out)
        partial = out.with_name(out.name + ".tmp")
        partial.write_text(text)
        partial.replace(out)
    for line in regressions:
        print(line, file=sys.stderr)
    return 1 if regressions else 0


def run(figures: list[Figure], trees: dict[str, Path], tmp: Path, repeat: int,
        timeout: float) -> dict[str, dict[str, list[float]]]:
    """Warm-up then ``repeat`` runs per figure, trees alternating within each round."""
    results: dict[str, dict[str, list[float]]] = {}
    for figure in figures:
        runs: dict[str, list[float]] = {label: [] for label in trees}
        usable = {label: measure(figure, tree, tmp, timeout) is not None
                  for label, tree in trees.items()}
        for _ in range(repeat):
            for label, tree in trees.items():
                if usable[label]:
                    seconds = measure(figure, tree, tmp, timeout)
                    if seconds is not None:
                        runs[label].append(seconds)
        results[figure.name] = runs
        shown = ", ".join(f"{label}: {_fmt(v)}" for label, v in runs.items())
        print(f"{figure.name}: {shown}", file=sys.stderr, flush=True)
    return results


if __name__ == "__main__":
    raise SystemExit(main())
