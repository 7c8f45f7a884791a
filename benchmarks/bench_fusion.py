"""Fusion against the number of scan lines, this tree and a reference tree in the same run.

Run from the repository root: ``python benchmarks/bench_fusion.py [--ref-src OLD/src]``
(``OLD`` e.g. from ``git archive <commit> src | tar -x -C OLD``). Extracts the scan lines of
Freiburg 079 (corrected) and Freiburg 101 (raw odometry) once, then, in one process per tree
(alternating, ``--rounds`` times, minimum CPU kept), fuses prefixes (the lines of the first 1/8,
1/4, 1/2 and all scans) and times the first pass's grouping (``incremental_groups`` where the
tree has it, else the union-find ``_union_groups``) and the whole ``fuse_groups``. Prints the
log-log slope of each against the number of lines (target: <= 1.1; grouping <= 0.1 s on the
whole logs) and, as its last line, one JSON object.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
LOGS = ROOT.parent / "shared" / "data" / "radish-logs"
CASES = {"freiburg-079": LOGS / "corrected" / "freiburg-079-corrected.log.gz",
         "fr101 raw": LOGS / "raw" / "fr101.carmen.log.gz"}
FIELDS = ("starts", "ends", "scans", "counts", "moments", "first", "last")
FRACTIONS = (8, 4, 2, 1)


def _cpu(fn) -> float:
    t0 = time.process_time()
    fn()
    return time.process_time() - t0


def _grouping(fusion, lines):
    """A zero-argument call of the tree's first-pass grouping on ``lines``."""
    p = fusion.FusionParams()
    if hasattr(fusion, "incremental_groups"):
        ordered = lines.subset(fusion._pass_order(lines, True))
        tol = (float(np.cos(p.angle_tolerance)), p.offset_tolerance, p.gap_tolerance,
               p.overlap_offset_tolerance, p.overlap_fraction)
        return lambda: fusion.incremental_groups(
            ordered.starts, ordered.ends, ordered.counts, ordered.moments, tol,
            angle_tolerance=p.angle_tolerance, straight_tolerance=p.straight_tolerance,
            cell_size=p.cell_size)
    keys, members, t_lo, t_hi, cell_lo, n_y, n_bins = fusion._grid_entries(
        lines.starts, lines.ends, p)
    reach = float(np.hypot(p.gap_tolerance, max(p.offset_tolerance,
                                                p.overlap_offset_tolerance))) + 1e-9
    args = (keys, members, t_lo, t_hi, lines.starts, lines.ends, lines.lengths,
            float(np.cos(p.angle_tolerance)), float(p.offset_tolerance), float(p.gap_tolerance),
            float(p.overlap_offset_tolerance), float(p.overlap_fraction), reach, len(lines),
            cell_lo, n_y, n_bins)
    return lambda: fusion._union_groups(*args)


def measure(cache: str) -> dict:
    """Per case and prefix: lines, grouping CPU s, fuse_groups CPU s (min of 3), this process's
    romap."""
    from romap.scans import fusion  # noqa: PLC0415
    from romap.scans.extract import ScanLines  # noqa: PLC0415

    out = {}
    for name in CASES:
        path = Path(cache) / f"{name}.npz"
        if not path.is_file():
            continue
        data = np.load(path)
        lines = ScanLines(*(data[f] for f in FIELDS))
        total = int(lines.scans.max()) + 1
        rows = []
        for frac in FRACTIONS:
            part = lines.subset(lines.scans < total // frac)
            group = _grouping(fusion, part)
            group()  # compile or load the kernels
            t_group = min(_cpu(group) for _ in range(3))
            t_all = min(_cpu(lambda part=part: fusion.fuse_groups(part)) for _ in range(3))
            rows.append([len(part), t_group, t_all])
        out[name] = rows
    return out


def _run_tree(src: Path, cache: str) -> dict:
    code = (f"import json, sys; sys.path.insert(0, {str(ROOT)!r}); "
            f"from benchmarks.bench_fusion import measure; print(json.dumps(measure({cache!r})))")
    done = subprocess.run([sys.executable, "-c", code], env=dict(os.environ, PYTHONPATH=str(src)),
                          capture_output=True, text=True, check=True)
    return json.loads(done.stdout.strip().splitlines()[-1])


def _slope(x: list[int], y: list[float]) -> float:
    return float(np.polyfit(np.log(x), np.log(y), 1)[0])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--ref-src", type=Path, help="the reference tree's src/ folder")
    parser.add_argument("--rounds", type=int, default=2)
    args = parser.parse_args()
    sys.path.insert(0, str(ROOT / "src"))
    from romap.pipeline import load_log  # noqa: PLC0415
    from romap.scans.extract import extract_lines  # noqa: PLC0415

    trees = {"this": ROOT / "src"} | ({"ref": args.ref_src.resolve()} if args.ref_src else {})
    with tempfile.TemporaryDirectory() as cache:
        for name, path in CASES.items():
            if path.is_file():
                lines = extract_lines(load_log(path))
                np.savez(Path(cache) / f"{name}.npz", **{f: getattr(lines, f) for f in FIELDS})
            else:
                print(f"{path} missing: skipped")
        best: dict = {}
        for _ in range(args.rounds):
            for tree, src in trees.items():
                for name, rows in _run_tree(src, cache).items():
                    old = best.setdefault(tree, {}).setdefault(name, rows)
                    best[tree][name] = [[r[0], min(r[1], o[1]), min(r[2], o[2])]
                                        for r, o in zip(rows, old, strict=True)]
    result = {}
    for tree, cases in best.items():
        for name, rows in cases.items():
            n = [r[0] for r in rows]
            slopes = {"grouping": round(_slope(n, [r[1] for r in rows]), 3),
                      "fuse_groups": round(_slope(n, [r[2] for r in rows]), 3)}
            for r in rows:
                print(f"{tree:4s} {name:13s} {r[0]:7d} lines  first-pass grouping {r[1]:.3f} s"
                      f"  fuse_groups {r[2]:.3f} s")
            print(f"{tree:4s} {name}: log-log slopes {slopes} (target <= 1.1)", flush=True)
            result.setdefault(tree, {})[name] = {"rows": rows, "slopes": slopes}
    print(json.dumps(result, separators=(",", ":")))


if __name__ == "__main__":
    main()
