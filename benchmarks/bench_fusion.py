"""Fusion against the number of scan lines: the union-find's growth (issue 17 item 5).

Run from the repository root: ``python benchmarks/bench_fusion.py``. Extracts the scan lines of
Freiburg 079 (corrected) and Freiburg 101 (raw odometry), then fuses prefixes (the lines of the
first 1/8, 1/4, 1/2 and all scans) and times the first pass's union-find, today's
(each pair tested in its canonical cell) and the old one (every shared grid key, kept in
``tests/scans/test_fusion_canonical.py``), interleaved, minimum CPU of 3, plus the whole
``fuse_groups``. Prints the log-log slope of each against the number of lines (target: <= 1.1)
and, as its last line, one JSON object.
"""

from __future__ import annotations

import json
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path[:0] = [str(ROOT / "src"), str(ROOT)]

from tests.scans.test_fusion_canonical import old_union_groups  # noqa: E402

from romap.pipeline import load_log  # noqa: E402
from romap.scans import fusion  # noqa: E402
from romap.scans.extract import ScanLines, extract_lines  # noqa: E402

LOGS = ROOT.parent / "shared" / "data" / "radish-logs"
CASES = {"freiburg-079": LOGS / "corrected" / "freiburg-079-corrected.log.gz",
         "fr101 raw": LOGS / "raw" / "fr101.carmen.log.gz"}


def prefix(lines: ScanLines, n_scans: int) -> ScanLines:
    keep = lines.scans < n_scans
    return ScanLines(*(getattr(lines, f)[keep] for f in (
        "starts", "ends", "scans", "counts", "moments", "first", "last")))


def union_args(lines: ScanLines) -> tuple:
    p = fusion.FusionParams()
    keys, members, t_lo, t_hi, cell_lo, n_y, n_bins = fusion._grid_entries(
        lines.starts, lines.ends, p)
    reach = float(np.hypot(p.gap_tolerance, max(p.offset_tolerance,
                                                p.overlap_offset_tolerance))) + 1e-9
    return ((keys, members, t_lo, t_hi, lines.starts, lines.ends, lines.lengths,
             float(np.cos(p.angle_tolerance)), float(p.offset_tolerance),
             float(p.gap_tolerance), float(p.overlap_offset_tolerance),
             float(p.overlap_fraction), reach, len(lines)), (cell_lo, n_y, n_bins))


def cpu(fn) -> float:
    t0 = time.process_time()
    fn()
    return time.process_time() - t0


def slope(x: list[int], y: list[float]) -> float:
    return float(np.polyfit(np.log(x), np.log(y), 1)[0])


def main() -> None:
    result = {}
    for name, path in CASES.items():
        if not path.is_file():
            print(f"{path} missing: skipped")
            continue
        log = load_log(path)
        lines = extract_lines(log)
        total = int(lines.scans.max()) + 1
        rows = []
        for frac in (8, 4, 2, 1):
            part = prefix(lines, total // frac)
            common, extra = union_args(part)
            new = fusion._union_groups(*common, *extra)
            old = old_union_groups(*common)
            assert np.array_equal(new, old), "the groups differ"
            t_new = t_old = t_all = float("inf")
            for _ in range(3):
                t_new = min(t_new, cpu(lambda c=common, e=extra: fusion._union_groups(*c, *e)))
                t_old = min(t_old, cpu(lambda c=common: old_union_groups(*c)))
                t_all = min(t_all, cpu(lambda part=part: fusion.fuse_groups(part)))
            rows.append({"lines": len(part), "union_s": round(t_new, 4),
                         "old_union_s": round(t_old, 4), "fuse_groups_s": round(t_all, 4)})
            print(f"{name:13s} {len(part):7d} lines  union-find {t_new:.3f} s (old {t_old:.3f} s)"
                  f"  fuse_groups {t_all:.3f} s", flush=True)
        n = [r["lines"] for r in rows]
        slopes = {k: round(slope(n, [r[k] for r in rows]), 3)
                  for k in ("union_s", "old_union_s", "fuse_groups_s")}
        print(f"{name}: log-log slopes {slopes} (target <= 1.1)")
        result[name] = {"rows": rows, "slopes": slopes}
    print(json.dumps(result, separators=(",", ":")))


if __name__ == "__main__":
    main()
