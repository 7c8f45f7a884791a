"""Scalar and per-group helpers of the numba Gibbs kernel (:mod:`romap.inference.kernel`).

Per-segment wall-dependent terms (:func:`seg`, :func:`energy`), histogram bins and angle folding
with the numpy model's bits (:func:`bin_of`, :func:`fbin`, :func:`fold`), the per-group lists of
Doors and Others, and :func:`sync`, the from-scratch rebuild of the group statistics, lines,
lists and energy caches that also writes the state's wall-dependent features.

These helpers are compiled only as parts of the cached kernels that call them
(:func:`~romap.inference.kernel.run_sweeps`, :func:`~romap.inference.kernel_energy.state_features`),
whose cache files hold their machine code, so they are not cached themselves: a first run does
not look each one up on disk and write a cache file for it.
"""

# numba kernels take flat positional arrays by design.
# ruff: noqa: PLR0917

from __future__ import annotations

import math

import numpy as np
from numba import njit

from romap.model import layout
from romap.model.walls import line_from_moments

line = njit(line_from_moments)
PAIR = layout.PAIR_INDEX
#: Returned as the distance bin of a Door/Other whose group has no Wall object.
NO_WALL = -2
#: Columns of the kernel's group statistics: the Wall-line moments (as in ``WallStats``), then
#: the 1/L-weighted moments ``Σ mid``, ``Σ ∫pp^T dl / L`` for the alignment quadratic form.
N_STATS = 12


@njit(error_model="numpy")
def bin_of(x, lo, inv_width, nb):
    """Histogram bin ``floor((x - lo) * inv_width)`` clamped to ``0..nb-1``."""
    return int(fbin(x, lo, inv_width, nb - 1.0))


@njit(error_model="numpy")
def fbin(x, lo, inv_width, top):
    """:func:`bin_of` as a float (``top`` = bins - 1): floored and clamped in floating point,
    branch-free so that loops over many segments vectorise; the same integer as flooring to
    int first."""
    return min(max(np.floor((x - lo) * inv_width), 0.0), top)


@njit(error_model="numpy")
def fold(x):
    """As :func:`romap.model.view.fold_angle`: ``d = x mod pi``, then ``pi - d`` if
    ``d > pi/2``, written as ``min(d, pi - d)`` (identical bits: ``pi - d`` is exact by
    Sterbenz for ``d`` in [pi/2, pi] and rounds to at least pi/2 otherwise)."""
    d = x - math.pi * np.floor(x * (1.0 / math.pi))
    return min(d, math.pi - d)


@njit(error_model="numpy")
def ind_loglik(z, nu):
    """Door indentation log density at standard score ``z`` without its constant: Gaussian
    (``nu`` 0) or Student-t with ``nu`` degrees of freedom."""
    if nu > 0.0:
        return -0.5 * (nu + 1.0) * math.log1p(z * z / nu)
    return -0.5 * z * z


@njit(error_model="numpy")
def seg(lab, has, ax, ay, bx, by, phi, nx, ny, c, psi, p):
    """Wall-dependent terms of one segment: (alignment, indentation log-lik, indentation,
    distance bin, angle bin); distance bin -1 for Walls, ``NO_WALL`` without a Wall line.

    ``p`` = (align std, align const, ind mean, 1 / ind std, ind const, dist lo,
    1 / dist width, dist bins, angle lo, 1 / angle width, angle bins, then the four weights read
    by :func:`energy` (its no-wall D/O weights include the group-without-Walls baseline), then
    the indentation's Student-t dof or 0 for a Gaussian, then the door rows' within-row stds of
    indentation and log-length, then the distance and angle terms of a Door/Other in a group
    without Walls, 0 or ``-log(bins)``).
    """
    if lab == 0:
        if not has:
            return 0.0, 0.0, 0.0, -1, -1
        da = nx * ax + ny * ay - c
        db = nx * bx + ny * by - c
        msd = (da * da + da * db + db * db) / 3.0
        return -msd / (2.0 * p[0] ** 2) + p[1], 0.0, 0.0, -1, -1
    if not has:
        return 0.0, 0.0, 0.0, NO_WALL, -1
    da = nx * ax + ny * ay - c
    db = nx * bx + ny * by - c
    dbin = bin_of(0.5 * (da + db), p[5], p[6], int(p[7]))
    abin = bin_of(fold(phi - psi), p[8], p[9], int(p[10]))
    if lab == 1:
        ind = min(abs(da), abs(db))
        z = (ind - p[2]) * p[3]
        return 0.0, ind_loglik(z, p[15]) + p[4], ind, dbin, abin
    return 0.0, 0.0, 0.0, dbin, abin


@njit(error_model="numpy")
def energy(li, al, il, dbin, look, p):
    """Weighted wall-dependent energy of one segment's terms (weights in ``p[11:15]``:
    alignment, indentation, no-wall D, no-wall O)."""
    if li == 0:
        return p[11] * al
    if dbin == NO_WALL:
        return p[12 + li]
    if li == 1:
        return look + p[12] * il
    return look


@njit(error_model="numpy")
def variance(n, s1, s2, std):
    if n < 0.5:
        return 0.0
    return -0.5 * max(0.0, s2 - s1 * s1 / n) / (std * std)


@njit(error_model="numpy")
def rows_energy(lab, cur, x, nc, wst, w, p):
    """Door-rows energy of a group with segment ``k`` (log-length ``x``, label ``cur``) set to
    ``lab``: ``nc`` the group's (energy, doors with a wall, Σ ind, Σ ind²) under ``lab``,
    ``wst`` its (doors, Σ log-length, Σ log-length²) under ``cur``; weights ``w[21:23]``,
    within-row stds ``p[16:18]``."""
    dn = (1.0 if lab == 1 else 0.0) - (1.0 if cur == 1 else 0.0)
    e = w[21] * variance(nc[1], nc[2], nc[3], p[16])
    return e + w[22] * variance(wst[0] + dn, wst[1] + dn * x, wst[2] + dn * x * x, p[17])


@njit(error_model="numpy")
def line_psi(st, ox, oy, out):
    """Line of a statistics row into ``out = [nx, ny, c, psi]`` (psi: direction angle)."""
    nx, ny, c = line(st[1], st[2], st[3], st[4], st[5], st[6], ox, oy)
    out[0], out[1], out[2], out[3] = nx, ny, c, math.atan2(nx, -ny)


@njit(error_model="numpy")
def moved_line(stats, s, moments, k, sign, outward, alt, aline):
    """Group ``s``'s statistics with segment ``k`` added (``sign`` 1) or removed (-1) into ``alt``,
    and that group's line into ``aline``; returns whether the group still has a Wall object."""
    alt[0] = stats[s, 0] + sign
    for q in range(moments.shape[1]):
        alt[1 + q] = stats[s, 1 + q] + sign * moments[k, q]
    has = alt[0] > 0.5
    if has:
        line_psi(alt, outward[s, 0], outward[s, 1], aline)
    return has


@njit(error_model="numpy")
def local_features(labels, len_table, pairs, group, out):
    """Set ``out`` to the features that do not read Wall lines (bias, length, pairs, no-wall of
    segments in no Wall-object group); :func:`sync` adds the rest."""
    for q in range(out.shape[0]):
        out[q] = 0.0
    for i in range(labels.shape[0]):
        out[labels[i]] += 1.0
        out[3 + labels[i]] += len_table[i, labels[i]]
        if group[i] < 0 and labels[i] > 0:
            out[17 + labels[i]] += 1.0
    for q in range(pairs.shape[0]):
        out[6 + PAIR[labels[pairs[q, 0]], labels[pairs[q, 1]]]] += 1.0


@njit(error_model="numpy")
def list_add(s, j, i, base, a, b, phi, lists, counts, pos, lgeo):
    """Append segment ``i`` to group ``s``'s list of kind ``j`` (0 Doors, 1 Others), stored from
    ``base`` (the group's first member slot); the list carries the geometry in columns
    ``lgeo[j, :, base + t]`` = (ax, ay, bx, by, phi)."""
    t = counts[s, j]
    lists[j, base + t] = i
    pos[i] = t
    lgeo[j, 0, base + t] = a[i, 0]
    lgeo[j, 1, base + t] = a[i, 1]
    lgeo[j, 2, base + t] = b[i, 0]
    lgeo[j, 3, base + t] = b[i, 1]
    lgeo[j, 4, base + t] = phi[i]
    counts[s, j] = t + 1


@njit(error_model="numpy")
def list_remove(s, j, i, base, lists, counts, pos, lgeo):
    """Remove segment ``i`` from its list (the last entry takes its place)."""
    t = pos[i]
    last = counts[s, j] - 1
    moved = lists[j, base + last]
    lists[j, base + t] = moved
    for q in range(5):
        lgeo[j, q, base + t] = lgeo[j, q, base + last]
    pos[moved] = t
    pos[i] = -1
    counts[s, j] = last


@njit(error_model="numpy")
def sync(labels, moments, outward, gptr, members, a, b, phi, loglen, p, ew, dlogp, alogp,
          stats, lines, has, cache, tot, wstats, lists, counts, pos, lgeo, out):
    """Rebuild statistics, lines, non-Wall lists and energy caches from the labels, and add the
    wall-dependent features (except the variance) to the kernel-layout vector ``out``.

    ``cache[g]`` = (wall-dependent energy, doors with a wall, Σ ind, Σ ind²) of group ``g``,
    computed segment by segment (the step uses the O(1) quadratic form only for moved lines);
    ``tot`` their sums over the groups; ``wstats[g]`` = (Doors, Σ log-length, Σ log-length²)
    of group ``g``; the door-rows features go to ``out[21:23]``.
    """
    for q in range(4):
        tot[q] = 0.0
    for s in range(outward.shape[0]):
        for q in range(stats.shape[1]):
            stats[s, q] = 0.0
        counts[s, 0] = 0
        counts[s, 1] = 0
        wstats[s, 0] = wstats[s, 1] = wstats[s, 2] = 0.0
        for t in range(gptr[s], gptr[s + 1]):
            i = members[t]
            if labels[i] == 0:
                stats[s, 0] += 1.0
                for q in range(11):
                    stats[s, 1 + q] += moments[i, q]
                pos[i] = -1
            else:
                list_add(s, labels[i] - 1, i, gptr[s], a, b, phi, lists, counts, pos, lgeo)
                if labels[i] == 1:
                    wstats[s, 0] += 1.0
                    wstats[s, 1] += loglen[i]
                    wstats[s, 2] += loglen[i] * loglen[i]
        has[s] = stats[s, 0] > 0.5
        if has[s]:
            line_psi(stats[s], outward[s, 0], outward[s, 1], lines[s])
        e = nd = s1 = s2 = 0.0
        for t in range(gptr[s], gptr[s + 1]):
            i = members[t]
            li = labels[i]
            al, il, ind, dbin, abin = seg(li, has[s], a[i, 0], a[i, 1], b[i, 0], b[i, 1],
                                           phi[i], lines[s, 0], lines[s, 1], lines[s, 2],
                                           lines[s, 3], p)
            look = ew[2 * li - 2, dbin] + ew[2 * li - 1, abin] if dbin >= 0 else 0.0
            e += energy(li, al, il, dbin, look, p)
            if li == 0:
                out[12] += al
            elif dbin == NO_WALL:  # a group without Walls
                out[17 + li] += 1.0
                out[12 + 2 * li] += p[18]  # its distance and angle baseline (0 unless
                out[13 + 2 * li] += p[19]  # templates_empty's uniform one)
            else:
                out[12 + 2 * li] += dlogp[li - 1, dbin]
                out[13 + 2 * li] += alogp[li - 1, abin]
                if li == 1:
                    out[13] += il
                    nd += 1.0
                    s1 += ind
                    s2 += ind * ind
        cache[s, 0], cache[s, 1], cache[s, 2], cache[s, 3] = e, nd, s1, s2
        tot[1] += nd
        tot[2] += s1
        tot[3] += s2
        out[21] += variance(nd, s1, s2, p[16])
        out[22] += variance(wstats[s, 0], wstats[s, 1], wstats[s, 2], p[17])


@njit(error_model="numpy")
def walls_energy(cnt, qx, qy, qxx, qxy, qyy, nx, ny, c, p):
    """Alignment energy of ``cnt`` Wall segments with 1/L-weighted moment sums under a line:
    ``Σ msd = n^T Q n - 2 c n·q + c² cnt``."""
    if cnt < 0.5:
        return 0.0
    msd = nx * nx * qxx + 2.0 * nx * ny * qxy + ny * ny * qyy - 2.0 * c * (nx * qx + ny * qy)
    msd += c * c * cnt
    return p[11] * (-msd / (2.0 * p[0] ** 2) + cnt * p[1])
