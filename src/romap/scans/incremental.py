"""Incremental fusion: each scan line is compared with the running fused lines near it.

A wall seen by k scans is k near-identical lines. Union-find over all compatible pairs compares
each of them with the others (k² tests per wall, so Freiburg 079's fusion grew with a log-log
slope of 1.5 in the number of lines); here every group keeps one *representative*, the total
least squares line of all its members' points with the extent of their ends, and a new line is
tested against the representatives of the groups registered in the grid cells its box touches:
the work per line is bounded by how many distinct surfaces are near it, not by how often the
robot saw them.

Lines are taken in scan order. A line joins the compatible group with the most points; any other
compatible group is merged into that one only when the merged points still lie on one line (the
root mean square distance of all their points from the merged TLS line at most
``straight_tolerance``), so the walls on either side of a corridor bend, bridged by a line at the
corner, stay two groups instead of becoming one chord.

:func:`incremental_groups` is the entry point; ``tests/scans/reference.py`` holds the same rule
without the grid (every current group a candidate), in plain Python, to test it against.
"""

from __future__ import annotations

import numba
import numpy as np

from romap import numba_cache
from romap.scans.pairs import compatible_xy, tls_line

numba_cache.configure()  # before any cache=True kernel is defined


@numba.njit(cache=True)
def _find(parent, i):
    root = i
    while parent[root] != root:
        root = parent[root]
    while parent[i] != root:
        nxt = parent[i]
        parent[i] = root
        i = nxt
    return root


@numba.njit(cache=True)
def _refit(g, g_cnt, g_mom, g_rep, points, k):  # noqa: PLR0917
    """Set group g's representative: TLS line of its statistics over the extent of points[:k]."""
    cx, cy, dx, dy, _ = tls_line(g_cnt[g], g_mom[g])
    lo = np.inf
    hi = -np.inf
    for p in range(k):
        t = (points[p, 0] - cx) * dx + (points[p, 1] - cy) * dy
        lo = min(lo, t)
        hi = max(hi, t)
    g_rep[g, 0] = cx + lo * dx
    g_rep[g, 1] = cy + lo * dy
    g_rep[g, 2] = cx + hi * dx
    g_rep[g, 3] = cy + hi * dy


@numba.njit(cache=True)
def _straight_if_merged(a, b, g_cnt, g_mom, straight_tol) -> bool:
    """Whether the points of groups a and b together lie on one line (rms within tolerance)."""
    return tls_line(g_cnt[a] + g_cnt[b], g_mom[a] + g_mom[b])[4] <= straight_tol


@numba.njit(cache=True)
def _join(i, cand, nc, parent, g_cnt, g_mom, g_rep, straight_tol):  # noqa: PLR0917
    """Line i joins the first candidate group (most points); the others merge into it when the
    result stays straight. Returns the group's root."""
    root = cand[0]
    points = np.empty((2 * nc + 2, 2))
    points[0] = g_rep[root, 0:2]
    points[1] = g_rep[root, 2:4]
    points[2] = g_rep[i, 0:2]
    points[3] = g_rep[i, 2:4]
    k = 4
    parent[i] = root
    g_cnt[root] += g_cnt[i]
    g_mom[root] += g_mom[i]
    for c in range(1, nc):
        other = cand[c]
        if _straight_if_merged(root, other, g_cnt, g_mom, straight_tol):
            parent[other] = root
            g_cnt[root] += g_cnt[other]
            g_mom[root] += g_mom[other]
            points[k] = g_rep[other, 0:2]
            points[k + 1] = g_rep[other, 2:4]
            k += 2
    _refit(root, g_cnt, g_mom, g_rep, points, k)
    return root


@numba.njit(cache=True)
def _sort_candidates(cand, nc, g_cnt):
    """Insertion sort of cand[:nc]: most points first, then the smaller root."""
    for a in range(1, nc):
        x = cand[a]
        b = a - 1
        while b >= 0 and (g_cnt[cand[b]] < g_cnt[x]
                          or (g_cnt[cand[b]] == g_cnt[x] and cand[b] > x)):
            cand[b + 1] = cand[b]
            b -= 1
        cand[b + 1] = x


@numba.njit(cache=True)
def _bin_of(rep, bin_width, n_bins):
    theta = np.arctan2(rep[3] - rep[1], rep[2] - rep[0]) % np.pi
    return min(int(np.floor(theta / bin_width)), n_bins - 1)


@numba.njit(cache=True)
def _register(key, root, parent, head, ent, n_e):  # noqa: PLR0917
    """Enter group ``root`` under ``key`` unless it is there (entries: key, group, next; grown
    when full). Returns (entries, count)."""
    slot = (key * 2654435761) % len(head)
    e = head[slot]
    while e >= 0:
        if ent[e, 0] == key and _find(parent, ent[e, 1]) == root:
            return ent, n_e
        e = ent[e, 2]
    if n_e == len(ent):
        bigger = np.empty((2 * len(ent), 3), np.int64)
        bigger[:n_e] = ent
        ent = bigger
    ent[n_e, 0] = key
    ent[n_e, 1] = root
    ent[n_e, 2] = head[slot]
    head[slot] = n_e
    return ent, n_e + 1


@numba.njit(cache=True)
def _grid_groups(starts, ends, counts, moments, cell_lo, cell_hi, grid,  # noqa: PLR0917
                 n_bins, tolerances, straight_tol):
    """Group roots (n,) of lines taken in index order; see the module docstring.

    Groups are registered in a hash grid keyed by (cell, angle bin of the representative); a line
    looks up the cells of its box in its own bin and two bins either side. Past two bins only
    the pair test's short-line rule joins, a line shorter than ``short_length`` with one of at
    least 1 m: short representatives are also entered in a *short* bin, which lines of 1 m or
    more look up, and representatives of 1 m or more in a *long* bin (over their whole box when
    they reach 1 m), which short lines look up. Stale entries (groups merged since) resolve to
    their root, and each root is tested once per line. ``grid``: (origin x, origin y, cell
    size, box margin, cells along y).
    """
    cos_tol, offset_tol, gap_tol, ov_tol, ov_frac = tolerances
    ox, oy, cell_size, margin, n_y_f = grid
    n_y = int(n_y_f)
    n = len(starts)
    bin_width = np.pi / n_bins
    short_bin, long_bin, n_keys = n_bins, n_bins + 1, n_bins + 2
    # Lines two bins apart or more differ by more than two bin widths: only a line shorter than
    # this can join across that angle (its turn across its length within twice the offset).
    short_length = 2.0 * offset_tol / np.sin(min(2.0 * bin_width, 0.5 * np.pi))
    parent = np.arange(n)
    g_cnt = counts.astype(np.float64)
    g_mom = moments.astype(np.float64).copy()
    g_rep = np.empty((n, 4))
    g_rep[:, 0:2] = starts
    g_rep[:, 2:4] = ends
    cells = 1
    for i in range(n):
        cells += (cell_hi[i, 0] - cell_lo[i, 0] + 1) * (cell_hi[i, 1] - cell_lo[i, 1] + 1)
    size = 1
    while size < 4 * cells:
        size *= 2
    head = np.full(size, -1, np.int64)
    ent = np.empty((2 * cells, 3), np.int64)
    n_e = 0
    stamp = np.full(n, -1, np.int64)
    cand = np.empty(n, np.int64)
    looks = np.empty(6, np.int64)
    for i in range(n):
        own = _bin_of(g_rep[i], bin_width, n_bins)
        length = np.hypot(ends[i, 0] - starts[i, 0], ends[i, 1] - starts[i, 1])
        n_look = 0
        for db in range(-2, 3):
            if db + 2 < n_bins:
                looks[n_look] = (own + db) % n_bins
                n_look += 1
        if length < short_length:
            looks[n_look] = long_bin
            n_look += 1
        elif length >= 1.0:
            looks[n_look] = short_bin
            n_look += 1
        nc = 0
        for cx in range(cell_lo[i, 0], cell_hi[i, 0] + 1):
            for cy in range(cell_lo[i, 1], cell_hi[i, 1] + 1):
                for k in range(n_look):
                    key = (cx * n_y + cy) * n_keys + looks[k]
                    e = head[(key * 2654435761) % size]
                    while e >= 0:
                        if ent[e, 0] == key:
                            r = _find(parent, ent[e, 1])
                            if stamp[r] != i:
                                stamp[r] = i
                                if compatible_xy(g_rep[r, 0], g_rep[r, 1], g_rep[r, 2],
                                                 g_rep[r, 3], starts[i, 0], starts[i, 1],
                                                 ends[i, 0], ends[i, 1], cos_tol, offset_tol,
                                                 gap_tol, ov_tol, ov_frac):
                                    cand[nc] = r
                                    nc += 1
                        e = ent[e, 2]
        root = i
        was_long = length >= 1.0
        if nc:
            _sort_candidates(cand, nc, g_cnt)
            was_long = np.hypot(g_rep[cand[0], 2] - g_rep[cand[0], 0],
                                g_rep[cand[0], 3] - g_rep[cand[0], 1]) >= 1.0
            root = _join(i, cand, nc, parent, g_cnt, g_mom, g_rep, straight_tol)
        rep = g_rep[root]
        rep_length = np.hypot(rep[2] - rep[0], rep[3] - rep[1])
        rbin = _bin_of(rep, bin_width, n_bins)
        for cx in range(cell_lo[i, 0], cell_hi[i, 0] + 1):
            for cy in range(cell_lo[i, 1], cell_hi[i, 1] + 1):
                base = (cx * n_y + cy) * n_keys
                ent, n_e = _register(base + rbin, root, parent, head, ent, n_e)
                if rep_length < short_length:
                    ent, n_e = _register(base + short_bin, root, parent, head, ent, n_e)
                elif rep_length >= 1.0:
                    ent, n_e = _register(base + long_bin, root, parent, head, ent, n_e)
        if rep_length >= 1.0 and not was_long:
            # Just reached 1 m: short lines anywhere along it must find it.
            x0 = int(np.floor((min(rep[0], rep[2]) - margin - ox) / cell_size))
            x1 = int(np.floor((max(rep[0], rep[2]) + margin - ox) / cell_size))
            y0 = int(np.floor((min(rep[1], rep[3]) - margin - oy) / cell_size))
            y1 = int(np.floor((max(rep[1], rep[3]) + margin - oy) / cell_size))
            for cx in range(max(x0, 0), x1 + 1):
                for cy in range(max(y0, 0), min(y1, n_y - 1) + 1):
                    ent, n_e = _register((cx * n_y + cy) * n_keys + long_bin, root, parent,
                                         head, ent, n_e)
    for i in range(n):
        parent[i] = _find(parent, i)
    return parent


def _cells(starts: np.ndarray, ends: np.ndarray, reach: float,
           cell_size: float) -> tuple[np.ndarray, np.ndarray, np.ndarray, int]:
    """First and last grid cell (n, 2) of each line's box grown by ``reach``, the grid's
    origin and its number of cells along y."""
    lo = np.minimum(starts, ends) - reach
    hi = np.maximum(starts, ends) + reach
    origin = lo.min(axis=0)
    c0 = np.floor((lo - origin) / cell_size).astype(np.int64)
    c1 = np.floor((hi - origin) / cell_size).astype(np.int64)
    return c0, c1, origin, int(c1[:, 1].max()) + 1


def incremental_groups(starts: np.ndarray, ends: np.ndarray, counts: np.ndarray,
                       moments: np.ndarray, tolerances: tuple[float, ...], *,
                       angle_tolerance: float, straight_tolerance: float,
                       cell_size: float = 1.0) -> np.ndarray:
    """Group root (n,) of every line, lines taken in the order given.

    ``tolerances``: (cos of the angle tolerance, offset, gap, overlap offset, overlap fraction),
    as in :class:`romap.scans.fusion.FusionParams`.
    """
    n = len(starts)
    if n == 0:
        return np.zeros(0, np.int64)
    reach = max(tolerances[1], tolerances[2], tolerances[3])
    c0, c1, origin, n_y = _cells(starts, ends, reach, cell_size)
    n_bins = max(int(np.floor(np.pi / (2.0 * angle_tolerance))), 1)
    grid = (float(origin[0]), float(origin[1]), float(cell_size), float(reach), float(n_y))
    return _grid_groups(np.ascontiguousarray(starts, np.float64),
                        np.ascontiguousarray(ends, np.float64),
                        np.asarray(counts, np.float64), np.asarray(moments, np.float64),
                        c0, c1, grid, n_bins, tuple(float(t) for t in tolerances),
                        float(straight_tolerance))
