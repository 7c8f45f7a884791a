"""Fusion of this tree against another source tree on the six shared corrected logs.

Run from the repository root: ``python benchmarks/compare_fusion.py --ref-src OLD/src``
(``OLD`` e.g. from ``git archive <commit> src | tar -x -C OLD``). For each log, in one process
per tree: fused segments, the misalignment score (share of laser returns within 5 cm of a fused
segment, :func:`romap.align.score.misalignment_score`, the figure map.json carries), total
segment length and the fusion's CPU time (min of ``--repeat``). Prints one table and, as its
last line, one JSON object.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
LOGS = ROOT.parent / "shared" / "data" / "radish-logs" / "corrected"
NAMES = ("aces", "csail", "freiburg-079", "freiburg-101", "intel", "seattle")


def measure(repeat: int) -> dict:
    """Figures of the romap on sys.path, per log."""
    import numpy as np  # noqa: PLC0415

    from romap.align.score import misalignment_score  # noqa: PLC0415
    from romap.pipeline import load_log  # noqa: PLC0415
    from romap.scans.extract import extract_lines  # noqa: PLC0415
    from romap.scans.fusion import fuse_lines  # noqa: PLC0415

    out = {}
    for name in NAMES:
        path = LOGS / f"{name}-corrected.log.gz"
        if not path.is_file():
            continue
        log = load_log(path)
        lines = extract_lines(log)
        seg_map = fuse_lines(lines, source=log.source)
        best = float("inf")
        for _ in range(repeat):
            t0 = time.process_time()
            fuse_lines(lines, source=log.source)
            best = min(best, time.process_time() - t0)
        length = float(np.hypot(*(seg_map.ends - seg_map.starts).T).sum())
        out[name] = {"lines": len(lines), "segments": len(seg_map), "length_m": round(length, 1),
                     "score": round(misalignment_score(log, seg_map), 4),
                     "fuse_s": round(best, 3)}
    return out


def run_tree(src: Path, repeat: int) -> dict:
    env = dict(os.environ, PYTHONPATH=str(src))
    code = (f"import json, sys; sys.path.insert(0, {str(ROOT)!r}); "
            f"from benchmarks.compare_fusion import measure; "
            f"print(json.dumps(measure({repeat})))")
    done = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True,
                          text=True, check=True)
    return json.loads(done.stdout.strip().splitlines()[-1])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--ref-src", type=Path, required=True, help="the other tree's src/")
    parser.add_argument("--repeat", type=int, default=2)
    args = parser.parse_args()
    this = run_tree(ROOT / "src", args.repeat)
    ref = run_tree(args.ref_src.resolve(), args.repeat)
    print("| log | scan lines | segments (ref -> this) | score (ref -> this) "
          "| length m (ref -> this) | fusion s (ref -> this) |")
    print("| --- | --- | --- | --- | --- | --- |")
    for name, now in this.items():
        old = ref.get(name, {})
        print(f"| {name} | {now['lines']} | {old.get('segments')} -> {now['segments']} "
              f"| {old.get('score')} -> {now['score']} | {old.get('length_m')} -> "
              f"{now['length_m']} | {old.get('fuse_s')} -> {now['fuse_s']} |")
    print(json.dumps({"this": this, "ref": ref}, separators=(",", ":")))


if __name__ == "__main__":
    main()
