"""Plain-Python reference of :func:`romap.scans.incremental.incremental_groups`: the same rule
with every current group a candidate (no grid), for the tests."""

from __future__ import annotations

import numpy as np

from romap.scans.pairs import compatible_xy, tls_line


def reference_groups(starts: np.ndarray, ends: np.ndarray, counts: np.ndarray,
                     moments: np.ndarray, tolerances: tuple[float, ...], *,
                     straight_tolerance: float) -> list[int]:
    """The rule of :func:`incremental_groups` in plain Python, every current group a candidate."""
    compatible = compatible_xy.py_func
    n = len(starts)
    parent = list(range(n))
    cnt = [float(c) for c in counts]
    mom = [np.asarray(m, float).copy() for m in moments]
    rep = [np.r_[starts[i], ends[i]].astype(float) for i in range(n)]
    roots: list[int] = []

    def straight(c: float, m: np.ndarray) -> bool:
        return tls_line.py_func(c, m)[4] <= straight_tolerance

    for i in range(n):
        cand = [r for r in roots if compatible(*rep[r], *rep[i], *tolerances)]
        cand.sort(key=lambda r: (-cnt[r], r))
        if not cand:
            roots.append(i)
            continue
        root = cand[0]
        points = [rep[root][:2], rep[root][2:], rep[i][:2], rep[i][2:]]
        parent[i] = root
        cnt[root] += cnt[i]
        mom[root] = mom[root] + mom[i]
        for other in cand[1:]:
            if straight(cnt[root] + cnt[other], mom[root] + mom[other]):
                parent[other] = root
                roots.remove(other)
                cnt[root] += cnt[other]
                mom[root] = mom[root] + mom[other]
                points += [rep[other][:2], rep[other][2:]]
        cx, cy, dx, dy, _ = tls_line.py_func(cnt[root], mom[root])
        t = [(p[0] - cx) * dx + (p[1] - cy) * dy for p in points]
        rep[root] = np.array([cx + min(t) * dx, cy + min(t) * dy,
                              cx + max(t) * dx, cy + max(t) * dy])
    def find(i: int) -> int:
        while parent[i] != i:
            i = parent[i]
        return i

    return [find(i) for i in range(n)]
