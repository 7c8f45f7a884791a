"""Pairs of points within a distance, with numpy only (a cell grid, no k-d tree).

The same pairs as ``scipy.spatial.cKDTree(points).query_pairs(radius)`` (squared distance
``dx² + dy² <= radius²``), without importing ``scipy.spatial`` (0.7 s of qhull, k-d trees,
sparse and linear algebra), which labelling a map needs for nothing else. Points are binned
into square cells of side ``radius``; a pair within ``radius`` lies in one cell or in two
adjacent ones, so each cell is compared with itself and with four of its eight neighbours
(each adjacent pair of cells once). Linear in the number of points for bounded density.
"""

from __future__ import annotations

import numpy as np

#: The four neighbouring cells compared with a cell (the other four see it from their side).
_FORWARD = ((1, -1), (1, 0), (1, 1), (0, 1))


def _ranges(starts: np.ndarray, stops: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """For ranges ``starts[i]:stops[i]``: the owner ``i`` and the value of every element."""
    sizes = np.maximum(stops - starts, 0)
    owner = np.repeat(np.arange(len(starts)), sizes)
    first = np.cumsum(sizes) - sizes
    return owner, starts[owner] + np.arange(int(sizes.sum())) - first[owner]


def close_pairs(points: np.ndarray, radius: float) -> np.ndarray:
    """(P, 2) int64 pairs ``i < j`` of rows of ``points`` (n, 2) within ``radius``, sorted."""
    pts = np.asarray(points, dtype=float)
    n = len(pts)
    if n < 2 or not radius >= 0.0:
        return np.zeros((0, 2), dtype=np.int64)
    cell = np.floor(pts / (radius if radius > 0.0 else 1.0))
    # dense ranks of the cell coordinates (no overflow for any coordinate range)
    ux, rx = np.unique(cell[:, 0], return_inverse=True)
    uy, ry = np.unique(cell[:, 1], return_inverse=True)
    width = len(uy) + 1
    key = rx.astype(np.int64) * width + ry
    order = np.argsort(key, kind="stable")
    skey = key[order]
    cells, first = np.unique(skey, return_index=True)
    last = np.append(first[1:], n)
    where = np.searchsorted(cells, skey)  # each sorted point's cell
    # within a cell: every later point of the same cell
    owner, other = _ranges(np.arange(1, n + 1), last[where])
    left, right = [order[owner]], [order[other]]
    cx, cy = ux[rx[order]], uy[ry[order]]
    for dx, dy in _FORWARD:
        tx = np.searchsorted(ux, cx + dx)
        ty = np.searchsorted(uy, cy + dy)
        ok = ((tx < len(ux)) & (ty < len(uy))
              & (ux[np.minimum(tx, len(ux) - 1)] == cx + dx)
              & (uy[np.minimum(ty, len(uy) - 1)] == cy + dy))
        tkey = tx.astype(np.int64) * width + ty
        tc = np.searchsorted(cells, tkey)
        ok &= (tc < len(cells)) & (cells[np.minimum(tc, len(cells) - 1)] == tkey)
        src = np.flatnonzero(ok)
        tc = tc[src]
        owner, other = _ranges(first[tc], last[tc])
        left.append(order[src[owner]])
        right.append(order[other])
    i, j = np.concatenate(left), np.concatenate(right)
    d = pts[i] - pts[j]
    near = d[:, 0] * d[:, 0] + d[:, 1] * d[:, 1] <= radius * radius
    pairs = np.sort(np.stack([i[near], j[near]], axis=1), axis=1)
    return pairs[np.lexsort((pairs[:, 1], pairs[:, 0]))].astype(np.int64)
