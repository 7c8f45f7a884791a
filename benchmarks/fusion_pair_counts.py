"""Why the union-find fusion grows faster than its input: work counted per scan line.

Run from the repository root with a tree from before incremental fusion on the path (it counts
that tree's union-find): ``git archive 88f9336 src | tar -x -C OLD; PYTHONPATH=OLD/src python
benchmarks/fusion_pair_counts.py``. Extracts the scan
lines of Freiburg 079 (corrected) and Freiburg 101 (raw odometry) and runs, on prefixes of 1/8,
1/4, 1/2 and all scans, a copy of the canonical-cell union-find (the first fusion pass of
round two) that counts its work: grid entries (cells a line's box touches), entries per grid key,
sweep visits (pairs the sorted sweep reaches), canonical pairs (each pair in one cell), pair tests
(canonical pairs whose lines were not yet in one group) and joins, all per line; and the groups'
sizes (a wall seen by k scans is a group of about k lines). Counts only, no timing.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numba
import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from benchmarks.bench_fusion import CASES  # noqa: E402

from romap.pipeline import load_log  # noqa: E402
from romap.scans import fusion  # noqa: E402
from romap.scans.extract import extract_lines  # noqa: E402


def union_args(lines) -> tuple:
    """The old union-find's arguments for ``lines``: (common, (cell_lo, n_y, n_bins))."""
    p = fusion.FusionParams()
    keys, members, t_lo, t_hi, cell_lo, n_y, n_bins = fusion._grid_entries(
        lines.starts, lines.ends, p)
    reach = float(np.hypot(p.gap_tolerance, max(p.offset_tolerance,
                                                p.overlap_offset_tolerance))) + 1e-9
    return ((keys, members, t_lo, t_hi, lines.starts, lines.ends, lines.lengths,
             float(np.cos(p.angle_tolerance)), float(p.offset_tolerance),
             float(p.gap_tolerance), float(p.overlap_offset_tolerance),
             float(p.overlap_fraction), reach, len(lines)), (cell_lo, n_y, n_bins))


@numba.njit
def counted_union(keys, members, t_lo, t_hi, starts, ends, lengths, cos_tol,  # noqa: PLR0917
                  offset_tol, gap_tol, overlap_offset_tol, overlap_fraction, reach, n,
                  cell_lo, n_y, n_bins):
    """The canonical-cell union-find with counters: (roots, visits, canonical, tested, joined)."""
    parent = np.arange(n)
    m = len(keys)
    visits = canon = tested = joined = 0
    a = 0
    while a < m:
        b = a
        while b < m and keys[b] == keys[a]:
            b += 1
        cell = keys[a] // n_bins
        kx = cell // n_y
        ky = cell - kx * n_y
        for p in range(a, b):
            i = members[p]
            ix, iy = cell_lo[i, 0], cell_lo[i, 1]
            for q in range(p + 1, b):
                if t_lo[q] > t_hi[p] + reach:
                    break
                visits += 1
                j = members[q]
                if max(ix, cell_lo[j, 0]) != kx or max(iy, cell_lo[j, 1]) != ky:
                    continue
                canon += 1
                ri = fusion._find(parent, i)
                rj = fusion._find(parent, j)
                if ri == rj:
                    continue
                tested += 1
                if fusion._compatible(starts, ends, lengths, i, j, cos_tol, offset_tol,
                                      gap_tol, overlap_offset_tol, overlap_fraction):
                    joined += 1
                    parent[max(ri, rj)] = min(ri, rj)
        a = b
    for i in range(n):
        parent[i] = fusion._find(parent, i)
    return parent, visits, canon, tested, joined


def main() -> None:
    for name, path in CASES.items():
        if not path.is_file():
            print(f"{path} missing: skipped")
            continue
        lines = extract_lines(load_log(path))
        total = int(lines.scans.max()) + 1
        print(f"{name}: {total} scans")
        for frac in (8, 4, 2, 1):
            part = lines.subset(lines.scans < total // frac)
            common, extra = union_args(part)
            roots, visits, canon, tested, joined = counted_union(*common, *extra)
            n = len(part)
            _, key_sizes = np.unique(common[0], return_counts=True)
            sizes = np.sort(np.unique(roots, return_counts=True)[1])[::-1]
            print(f"  {n:6d} lines | cells/line {len(common[0]) / 3 / n:.2f}"
                  f" | entries/key mean {key_sizes.mean():.1f} max {key_sizes.max()}"
                  f" | per line: visits {visits / n:.0f} canonical {canon / n:.0f}"
                  f" tested {tested / n:.1f} joined {joined / n:.2f}"
                  f" | groups {len(sizes)}, largest {sizes[:3].tolist()},"
                  f" lines in groups >= 50: {sizes[sizes >= 50].sum() / n:.0%}", flush=True)


if __name__ == "__main__":
    main()
