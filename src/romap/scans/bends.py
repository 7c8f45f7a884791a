"""Split fused groups that bend: each straight piece of a wall gets its own segment.

Incremental fusion lets a group creep round a shallow bend (each new line lies within the offset
tolerance of the group's line, which tilts a little with every line), so one group can hold the
walls on both sides of a corridor bend and its fitted line is a chord. A group whose points lie
farther than half of ``tolerance`` (root mean square) from its total least squares line is split
where it bends: members are ordered by the position of their centroid along the line and cut
at the place that leaves the least squared residual (from prefix sums of the members'
sufficient statistics, so every cut is scored at once), when both sides are straight enough
(each side's rms at most half the whole's: a blurred straight wall, copies side by side, does
not get there); the two sides are split again in turn.
"""

from __future__ import annotations

import numpy as np

#: A side shorter than this many points is never cut off (noise, a corner piece).
MIN_POINTS = 10


def _sse(counts: np.ndarray, moments: np.ndarray) -> np.ndarray:
    """Squared distance sum of points from their TLS line, per row of summed statistics."""
    n = np.maximum(counts, 1.0)
    cx, cy = moments[:, 0] / n, moments[:, 1] / n
    sxx = moments[:, 2] / n - cx * cx
    sxy = moments[:, 3] / n - cx * cy
    syy = moments[:, 4] / n - cy * cy
    smallest = 0.5 * (sxx + syy - np.hypot(sxx - syy, 2.0 * sxy))
    return np.maximum(smallest, 0.0) * counts


def _best_cut(counts: np.ndarray, moments: np.ndarray) -> tuple[int, float, float]:
    """(index k: members [:k] and [k:], rms of the left side, rms of the right side) of the cut
    with the least total residual, members in order along the line; k = 0 when none fits."""
    c = np.cumsum(counts)
    m = np.cumsum(moments, axis=0)
    left_c, left_m = c[:-1], m[:-1]
    right_c, right_m = c[-1] - left_c, m[-1] - left_m
    ok = (left_c >= MIN_POINTS) & (right_c >= MIN_POINTS)
    if not ok.any():
        return 0, 0.0, 0.0
    sse_l, sse_r = _sse(left_c, left_m), _sse(right_c, right_m)
    total = np.where(ok, sse_l + sse_r, np.inf)
    k = int(np.argmin(total))
    return k + 1, float(np.sqrt(sse_l[k] / left_c[k])), float(np.sqrt(sse_r[k] / right_c[k]))


def _split_members(counts: np.ndarray, moments: np.ndarray, tolerance: float) -> np.ndarray:
    """Piece index (k,) of each member (members in order along the line)."""
    pieces = np.zeros(len(counts), np.int64)
    todo = [(0, len(counts))]
    next_piece = 1
    while todo:
        a, b = todo.pop()
        whole = float(np.sqrt(_sse(counts[a:b].sum(keepdims=True),
                                   moments[a:b].sum(axis=0, keepdims=True))[0]
                              / max(counts[a:b].sum(), 1)))
        if whole <= 0.5 * tolerance or b - a < 2:
            continue
        k, rms_l, rms_r = _best_cut(counts[a:b], moments[a:b])
        if k == 0 or max(rms_l, rms_r) > 0.5 * whole:
            continue
        pieces[a + k:b] = next_piece
        next_piece += 1
        todo += [(a, a + k), (a + k, b)]
    return pieces


def split_bends(counts: np.ndarray, moments: np.ndarray, groups: np.ndarray,
                tolerance: float) -> np.ndarray:
    """Group index (n,) per line after splitting every bent group of ``groups`` (n,)."""
    counts = np.asarray(counts, float)
    n_groups = int(groups.max()) + 1 if len(groups) else 0
    g_counts = np.bincount(groups, weights=counts, minlength=n_groups)
    g_moments = np.stack([np.bincount(groups, weights=moments[:, k], minlength=n_groups)
                          for k in range(5)], axis=1)
    rms = np.sqrt(_sse(g_counts, g_moments) / np.maximum(g_counts, 1.0))
    out = groups.astype(np.int64).copy()
    next_group = n_groups
    by_group = np.argsort(groups, kind="stable")
    first = np.searchsorted(groups[by_group], np.arange(n_groups + 1))
    n_members = np.diff(first)
    cand = np.flatnonzero((rms > 0.5 * tolerance) & (n_members >= 2)
                          & (g_counts >= 2 * MIN_POINTS))
    if len(cand) == 0:
        return out
    members = np.concatenate([by_group[first[g]:first[g + 1]] for g in cand])
    owner = np.repeat(np.arange(len(cand)), n_members[cand])
    centre = g_moments[cand, :2] / g_counts[cand, None]
    cov = g_moments[cand, 2:] / g_counts[cand, None] - np.c_[
        centre[:, 0] ** 2, centre[:, 0] * centre[:, 1], centre[:, 1] ** 2]
    theta = 0.5 * np.arctan2(2.0 * cov[:, 1], cov[:, 0] - cov[:, 2])
    rel = moments[members, :2] / counts[members, None] - centre[owner]
    along = rel[:, 0] * np.cos(theta[owner]) + rel[:, 1] * np.sin(theta[owner])
    order = np.lexsort((along, owner))
    members, owner = members[order], owner[order]
    worth = _first_cut_halves(counts[members], moments[members], owner, rms[cand])
    start = np.r_[0, np.cumsum(n_members[cand])]
    for k in np.flatnonzero(worth):
        ordered = members[start[k]:start[k + 1]]
        pieces = _split_members(counts[ordered], moments[ordered], tolerance)
        for piece in range(1, int(pieces.max()) + 1):
            out[ordered[pieces == piece]] = next_group
            next_group += 1
    return out


def _first_cut_halves(counts: np.ndarray, moments: np.ndarray, owner: np.ndarray,
                      whole_rms: np.ndarray) -> np.ndarray:
    """Per candidate group (members in order along its line, ``owner`` its index), whether its
    best cut leaves both sides at most half its rms: :func:`_best_cut` for all groups at once."""
    n_groups = len(whole_rms)
    first = np.searchsorted(owner, np.arange(n_groups))
    c = np.cumsum(counts)
    m = np.cumsum(moments, axis=0)
    base_c = np.where(first > 0, c[first - 1], 0.0)
    base_m = np.where((first > 0)[:, None], m[first - 1], 0.0)
    last = np.r_[first[1:], len(owner)] - 1
    total_c = c[last] - base_c
    total_m = m[last] - base_m
    left_c = c - base_c[owner]
    left_m = m - base_m[owner]
    right_c = total_c[owner] - left_c
    right_m = total_m[owner] - left_m
    ok = (left_c >= MIN_POINTS) & (right_c >= MIN_POINTS)
    sse_l, sse_r = _sse(left_c, left_m), _sse(right_c, right_m)
    total = np.where(ok, sse_l + sse_r, np.inf)
    best = np.lexsort((total, owner))[first]
    rms_l = np.sqrt(sse_l[best] / np.maximum(left_c[best], 1.0))
    rms_r = np.sqrt(sse_r[best] / np.maximum(right_c[best], 1.0))
    return ok[best] & (np.maximum(rms_l, rms_r) <= 0.5 * whole_rms)
