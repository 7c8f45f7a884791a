"""The numba Gibbs kernel for the built-in templates (same samples as the numpy reference).

A step at segment ``k`` in Wall-object group ``s`` (a hallway side, a run of one, or a room's
wall line: :mod:`romap.model.wall_groups`) evaluates ``p(y_k | y_-k)`` for W, D, O. The
alternatives that flip ``k``'s Wall membership move the group's Wall line, so every
wall-dependent term of the group is re-evaluated under the moved line: the Walls' alignment
terms in O(1) from a quadratic form in extra statistics (``Σ ∫ p p^T dl / L`` etc.), the Doors
and Others by one pass over the group's current Doors and Others (kept in per-group lists).
Groups have bounded extent, so that pass is bounded and a sweep is linear in the unit's size.
Terms under the current line come from per-group caches (energy, door count, Σ indentation,
Σ indentation²) updated on acceptance; the unit-wide indentation variance reads their running
sums over groups. Statistics, lists and caches are rebuilt from scratch after every sweep, in
the same pass that computes the state's feature vector, so no rounding drift accumulates.

A chain near equilibrium rarely changes a label (about 0.5 changes per sweep of 100 segments
with learned weights), so most steps see exactly the group state of their previous visit: each
segment's group terms for its three labels are memoised with a per-group version number and
reused while the version is unchanged (bit for bit the values recomputation would give); a
sweep that changes no label repeats the previous feature vector instead of resynchronising.
Compiled with ``cache=True`` so a second process starts fast.
"""

# numba kernels take flat positional arrays by design.
# ruff: noqa: PLR0917

from __future__ import annotations

import math
import os
import sys
import threading

import numpy as np
from numba import njit

from romap import numba_cache
from romap.inference.draw import draw_from_cdf, label_cdf
from romap.inference.kernel_load import load_cached
from romap.inference.kernel_recess import recess_energy as _recess_energy
from romap.inference.kernel_recess import recess_features as _recess_features
from romap.inference.kernel_terms import N_STATS
from romap.inference.kernel_terms import energy as _energy
from romap.inference.kernel_terms import fbin as _fbin
from romap.inference.kernel_terms import fold as _fold
from romap.inference.kernel_terms import list_add as _list_add
from romap.inference.kernel_terms import list_remove as _list_remove
from romap.inference.kernel_terms import local_features as _local_features
from romap.inference.kernel_terms import moved_line as _moved_line
from romap.inference.kernel_terms import rows_energy as _rows_energy
from romap.inference.kernel_terms import seg as _seg
from romap.inference.kernel_terms import sync as _sync
from romap.inference.kernel_terms import variance as _variance
from romap.inference.kernel_terms import walls_energy as _walls_energy
from romap.model import layout
from romap.model.instance import HallwayInstance
from romap.model.model import RomapModel
from romap.model.submodels import StudentT
from romap.model.templates_local import SegmentLength
from romap.model.templates_rows import DoorRows
from romap.model.templates_wall import (
    DoorIndentation,
    IndentationVariance,
    WallAlignment,
    WallRelation,
)
from romap.model.view import LabelView

numba_cache.configure()  # before any cache=True kernel is defined

#: Seconds of compiling (or loading) before the one-line notice appears.
NOTICE_AFTER_S = 1.0
COMPILE_NOTICE = ("romap: compiling the labelling kernel (first run after installing, "
                  "cached for later runs) ...")

_cdf = njit(label_cdf)  # compiled into run_sweeps (its cache holds them), not cached alone
_pick = njit(draw_from_cdf)
_PAIR = layout.PAIR_INDEX


@njit(cache=True, error_model="numpy")
def run_sweeps(labels, uniforms, w, len_table, a, b, phi, loglen, group, outward, moments,
               pairs, nbr_ptr, nbr_idx, gptr, members, p, dlogp, alogp, ew, sv, use_walls,
               reuse, rec_ends, jambs, jptr, jpartner, jrole, use_recess, rows, student_t,
               trace, feats):
    """Systematic-scan sweeps; see :func:`romap.inference.reference.reference_sweeps`.

    ``w`` kernel-layout weights; ``p`` scalar parameters (see
    :func:`romap.inference.kernel_terms.seg`); ``moments`` (n, 11)
    per-segment ``[L, ∫x, ∫y, ∫xx, ∫xy, ∫yy, x̄, ȳ, ∫xx/L, ∫xy/L, ∫yy/L]`` (a group's statistics
    row is the count followed by their sums); ``ew`` weighted histogram tables (distance D,
    angle D, distance O, angle O). ``group`` (n,) Wall-object group or -1, ``gptr``/``members``
    the groups' CSR member lists, ``outward`` (G, 2) their normals. A group's Door and Other
    lists live in ``lists[j, gptr[g]:gptr[g + 1]]`` (capacity = its member count).

    ``reuse``: memoise the group terms of each segment's three labels (``memo[k]``, the rows
    ``new_cache``) with the version of its group when they were computed (``seen[k]``).
    ``version[s]`` increases on every accepted label change in Wall-object group ``s`` and at the
    resynchronisation after a sweep with such a change (it may change the bits of the group's
    statistics, lists and cache), so while it is unchanged the group's labels and arrays are bit
    for bit the same and so is a recomputed row. A sweep without any label change copies the
    previous feature vector (same labels, same state). ``reuse=False`` recomputes everything
    every step; both give identical samples and features.

    ``rec_ends``, ``jambs``, ``jptr``/``jpartner``/``jrole``: the recess geometry
    (:class:`romap.model.recess.RecessGeometry`), read when ``use_recess``.
    """
    n = labels.shape[0]
    ng = max(outward.shape[0], 1)
    stats = np.zeros((ng, N_STATS))
    excl = np.zeros(N_STATS)
    alt = np.zeros(N_STATS)
    lines = np.zeros((ng, 4))
    aline = np.zeros(4)
    has = np.zeros(ng, dtype=np.bool_)
    cache = np.zeros((ng, 4))
    tot = np.zeros(4)  # Σ over groups of cache[:, 1:4] (door counts and indentation sums)
    wstats = np.zeros((ng, 3))  # per group: Doors, Σ log-length, Σ log-length² (door rows)
    new_cache = np.zeros((3, 4))
    lists = np.zeros((2, max(n, 1)), dtype=np.int64)
    lgeo = np.zeros((2, 5, max(n, 1)))
    counts = np.zeros((ng, 2), dtype=np.int64)
    pos = np.full(n, -1, dtype=np.int64)
    e = np.zeros(3)
    version = np.zeros(ng, dtype=np.int64)
    dirty = np.zeros(ng, dtype=np.bool_)
    seen = np.full(n, -1, dtype=np.int64)  # version of group[k] when memo[k] was computed
    memo = np.zeros((n, 3, 4))
    stamp = 0  # increases on every label change anywhere and on every resynchronisation
    seen_all = np.full(n, -1, dtype=np.int64)  # stamp when cdf[k] was computed
    cdf = np.zeros((n, 3))  # label_cdf of k's conditional energies
    fb = np.zeros((2, 3, max(n, 1)))  # per list entry: joint bin, (Doors) ind, ind term
    # joint tables: ewj[j, d * na + a] = ew[2j, d] + ew[2j+1, a] (the same sum, one lookup)
    nd_, na = int(p[7]), int(p[10])
    ewj = np.zeros((2, nd_ * na))
    for j in range(2):
        for d in range(nd_):
            for q in range(na):
                ewj[j, d * na + q] = ew[2 * j, d] + ew[2 * j + 1, q]
    wv = w[20]
    scratch = np.zeros(layout.N_KERNEL)
    if use_walls:
        _sync(labels, moments, outward, gptr, members, a, b, phi, loglen, p, ew, dlogp, alogp,
              stats, lines, has, cache, tot, wstats, lists, counts, pos, lgeo, scratch)
    for sweep in range(uniforms.shape[0]):
        changed = False
        for k in range(n):
            cur = labels[k]
            s = group[k]
            if reuse and seen_all[k] == stamp:  # nothing changed since k's last visit
                new = _pick(cdf[k, 0], cdf[k, 1], cdf[k, 2], uniforms[sweep, k])
            else:
                for lab in range(3):
                    e[lab] = w[lab] + w[3 + lab] * len_table[k, lab]
                for t in range(nbr_ptr[k], nbr_ptr[k + 1]):
                    yj = labels[nbr_idx[t]]
                    for lab in range(3):
                        e[lab] += w[6 + _PAIR[lab, yj]]
                if use_recess:
                    _recess_energy(k, labels, rec_ends, jptr, jpartner, jrole, w, e)
                alt_has = False
                if use_walls and s < 0:  # no group: the no-wall weights alone
                    e[1] += w[18]
                    e[2] += w[19]
                elif use_walls and reuse and seen[k] == version[s]:
                    for lab in range(3):
                        for q in range(4):
                            new_cache[lab, q] = memo[k, lab, q]
                        e[lab] += new_cache[lab, 0] + wv * _variance(
                            new_cache[lab, 1] + (tot[1] - cache[s, 1]),
                            new_cache[lab, 2] + (tot[2] - cache[s, 2]),
                            new_cache[lab, 3] + (tot[3] - cache[s, 3]), sv)
                        if rows is not None:
                            e[lab] += _rows_energy(lab, cur, loglen[k], new_cache[lab],
                                                   wstats[s], w, p)
                elif use_walls:
                    sign = -1.0 if cur == 0 else 1.0
                    alt_has = _moved_line(stats, s, moments, k, sign, outward, alt, aline)
                    # Walls other than k under the moved line: O(1) quadratic form
                    for q in range(N_STATS):
                        excl[q] = alt[q] if cur == 0 else stats[s, q]
                    ea = 0.0
                    if alt_has:
                        ea = _walls_energy(excl[0], excl[7], excl[8], excl[9], excl[10], excl[11],
                                           aline[0], aline[1], aline[2], p)
                    # Doors and Others other than k under the moved line: one pass
                    nd = s1 = s2 = 0.0
                    if alt_has:
                        base = gptr[s]
                        # views of the group's lists: indices from range() are known to be
                        # non-negative (no wraparound test), so these loops vectorise
                        ldo = lgeo[0, :, base:base + counts[s, 0]]
                        lot = lgeo[1, :, base:base + counts[s, 1]]
                        anx, any_, ac, apsi = aline[0], aline[1], aline[2], aline[3]
                        dlo, dinv, dtop = p[5], p[6], p[7] - 1.0
                        alo, ainv, atop = p[8], p[9], p[10] - 1.0
                        imu, iinv, iw, ic, inu = p[2], p[3], p[12], p[4], p[15]
                        # phase 1 (no reductions, vectorisable): bins of every entry, and
                        # the indentation and its term for Doors only
                        for t in range(counts[s, 0]):  # Doors
                            da = anx * ldo[0, t] + any_ * ldo[1, t] - ac
                            db = anx * ldo[2, t] + any_ * ldo[3, t] - ac
                            fb[0, 0, t] = (_fbin(0.5 * (da + db), dlo, dinv, dtop) * na
                                           + _fbin(_fold(ldo[4, t] - apsi), alo, ainv,
                                                   atop))
                            ind = min(abs(da), abs(db))
                            fb[0, 1, t] = ind
                            fb[0, 2, t] = (ind - imu) * iinv
                        if student_t is not None:  # Student-t (the switch once, not per Door)
                            for t in range(counts[s, 0]):
                                z = fb[0, 2, t]
                                fb[0, 2, t] = iw * (-0.5 * (inu + 1.0) * math.log1p(z * z / inu)
                                                    + ic)
                        else:
                            for t in range(counts[s, 0]):
                                z = fb[0, 2, t]
                                fb[0, 2, t] = iw * (-0.5 * z * z + ic)
                        for t in range(counts[s, 1]):  # Others: bins only
                            da = anx * lot[0, t] + any_ * lot[1, t] - ac
                            db = anx * lot[2, t] + any_ * lot[3, t] - ac
                            fb[1, 0, t] = (_fbin(0.5 * (da + db), dlo, dinv, dtop) * na
                                           + _fbin(_fold(lot[4, t] - apsi), alo, ainv,
                                                   atop))
                        # phase 2: the sums in list order, k's own entry skipped
                        skip = pos[k] if cur == 1 else -1
                        for t in range(counts[s, 0]):  # Doors
                            if t == skip:
                                continue
                            ind = fb[0, 1, t]
                            ea += ewj[0, int(fb[0, 0, t])] + fb[0, 2, t]
                            nd += 1.0
                            s1 += ind
                            s2 += ind * ind
                        skip = pos[k] if cur == 2 else -1
                        for t in range(counts[s, 1]):  # Others
                            if t == skip:
                                continue
                            ea += ewj[1, int(fb[1, 0, t])]
                    else:
                        for j in range(2):
                            others = counts[s, j] - (1 if cur == j + 1 else 0)
                            ea += others * p[13 + j]
                    # the other segments under the current line: the cache minus k's own terms
                    al, il, ind, dbin, abin = _seg(cur, has[s], a[k, 0], a[k, 1], b[k, 0], b[k, 1],
                                                   phi[k], lines[s, 0], lines[s, 1], lines[s, 2],
                                                   lines[s, 3], p)
                    look = ew[2 * cur - 2, dbin] + ew[2 * cur - 1, abin] if dbin >= 0 else 0.0
                    door = 1.0 if cur == 1 and dbin >= 0 else 0.0
                    ec = cache[s, 0] - _energy(cur, al, il, dbin, look, p)
                    nc = cache[s, 1] - door
                    c1 = cache[s, 2] - door * ind
                    c2 = cache[s, 3] - door * ind * ind
                    for lab in range(3):
                        if lab == cur:
                            for q in range(4):
                                new_cache[lab, q] = cache[s, q]
                        else:
                            if (lab == 0) == (cur == 0):
                                hh, line = has[s], lines[s]
                                be, bn, b1, b2 = ec, nc, c1, c2
                            else:
                                hh, line = alt_has, aline
                                be, bn, b1, b2 = ea, nd, s1, s2
                            al, il, ind, dbin, abin = _seg(lab, hh, a[k, 0], a[k, 1], b[k, 0],
                                                           b[k, 1], phi[k], line[0], line[1],
                                                           line[2], line[3], p)
                            look = (ew[2 * lab - 2, dbin] + ew[2 * lab - 1, abin]
                                    if dbin >= 0 else 0.0)
                            door = 1.0 if lab == 1 and dbin >= 0 else 0.0
                            new_cache[lab, 0] = be + _energy(lab, al, il, dbin, look, p)
                            new_cache[lab, 1] = bn + door
                            new_cache[lab, 2] = b1 + door * ind
                            new_cache[lab, 3] = b2 + door * ind * ind
                        for q in range(4):
                            memo[k, lab, q] = new_cache[lab, q]
                        e[lab] += new_cache[lab, 0] + wv * _variance(
                            new_cache[lab, 1] + (tot[1] - cache[s, 1]),
                            new_cache[lab, 2] + (tot[2] - cache[s, 2]),
                            new_cache[lab, 3] + (tot[3] - cache[s, 3]), sv)
                        if rows is not None:
                            e[lab] += _rows_energy(lab, cur, loglen[k], new_cache[lab],
                                                   wstats[s], w, p)
                    seen[k] = version[s]
                c0, c1, c2 = _cdf(e[0], e[1], e[2])
                cdf[k, 0], cdf[k, 1], cdf[k, 2] = c0, c1, c2
                seen_all[k] = stamp
                new = _pick(c0, c1, c2, uniforms[sweep, k])
            if new != cur:
                labels[k] = new
                changed = True
                stamp += 1
                if use_walls and s >= 0:
                    version[s] += 1
                    dirty[s] = True
                    if (new == 0) != (cur == 0):  # the moved line (not computed on reuse)
                        sign = -1.0 if cur == 0 else 1.0
                        alt_has = _moved_line(stats, s, moments, k, sign, outward, alt, aline)
                        for q in range(N_STATS):
                            stats[s, q] = alt[q]
                        has[s] = alt_has
                        for q in range(4):
                            lines[s, q] = aline[q]
                    if cur != 0:
                        _list_remove(s, cur - 1, k, gptr[s], lists, counts, pos, lgeo)
                    if new != 0:
                        _list_add(s, new - 1, k, gptr[s], a, b, phi, lists, counts, pos, lgeo)
                    if cur == 1 or new == 1:  # the group's door-rows width statistics
                        dn = 1.0 if new == 1 else -1.0
                        x = loglen[k]
                        wstats[s, 0] += dn
                        wstats[s, 1] += dn * x
                        wstats[s, 2] += dn * x * x
                    for q in range(1, 4):
                        tot[q] += memo[k, new, q] - cache[s, q]
                    for q in range(4):
                        cache[s, q] = memo[k, new, q]
        # resynchronise (no drift) and record the state's features in the same pass
        for i in range(n):
            trace[sweep, i] = labels[i]
        out = feats[sweep]
        if reuse and sweep > 0 and not changed:
            for q in range(out.shape[0]):  # same labels, same state: the same features
                out[q] = feats[sweep - 1, q]
            continue
        _local_features(labels, len_table, pairs, group, out)
        if use_recess:
            _recess_features(labels, rec_ends, jambs, out)
        if use_walls:
            _sync(labels, moments, outward, gptr, members, a, b, phi, loglen, p, ew, dlogp,
                  alogp, stats, lines, has, cache, tot, wstats, lists, counts, pos, lgeo, out)
            out[20] = _variance(tot[1], tot[2], tot[3], sv)
            for q in range(ng):
                if dirty[q]:
                    version[q] += 1
                    dirty[q] = False
        stamp += 1


class KernelSweeper:
    """Packs a model and one hallway into arrays and runs :func:`run_sweeps` on them.

    ``reuse`` (default True): memoise group terms between visits (see :func:`run_sweeps`);
    False recomputes every step (same samples; for tests and benchmarks).
    """

    def __init__(self, model: RomapModel, inst: HallwayInstance, reuse: bool = True) -> None:
        self.inst = inst
        self.reuse = bool(reuse)
        self.index = np.zeros(model.n_features, dtype=np.int64)
        w = np.zeros(layout.N_KERNEL)
        for t in model.templates:
            if t.kernel_slot is None:
                msg = f"template {t.name!r} has no numba kernel"
                raise ValueError(msg)
            sl = model.slices[t.name]
            self.index[sl] = np.arange(t.kernel_slot, t.kernel_slot + t.n_features)
            w[self.index[sl]] = model.weights[sl]
        self.w = w
        self.use_walls = model.wall_dependent
        #: None when the model has no door rows / a Gaussian indentation: that code is left out
        #: of the compiled kernel (numba prunes branches on arguments typed None)
        self.rows = True if w[21] != 0.0 or w[22] != 0.0 else None
        self.use_recess = any(t.kernel_slot == layout.RECESS for t in model.templates)
        self.len_table = np.zeros((inst.n, 3))
        align_std, ind_mean, ind_std, self.sv = 0.03, 0.1, 0.1, 0.05
        row_ind_std, row_width_std = 0.05, 0.1
        ind_nu, ind_const = 0.0, -math.log(ind_std) - 0.5 * math.log(2 * math.pi)
        dlo, dwidth, alo, awidth = -2.0, 0.1, 0.0, 0.2
        empty_d = empty_a = 0.0  # distance/angle terms of a Door/Other in a group without Walls
        self.dlogp, self.alogp = np.zeros((2, 1)), np.zeros((2, 1))
        for t in model.templates:
            if isinstance(t, SegmentLength):
                view = LabelView.create(inst, np.zeros(inst.n, dtype=np.int64))
                self.len_table = np.ascontiguousarray(t.table(view))
            elif isinstance(t, WallAlignment):
                align_std = t.std
            elif isinstance(t, DoorIndentation):
                ind_mean, ind_std = t.model.mean, t.model.std
                ind_const = -math.log(ind_std) - 0.5 * math.log(2 * math.pi)
                if isinstance(t.model, StudentT):
                    ind_nu, ind_const = t.model.nu, t.model.log_const()
            elif isinstance(t, IndentationVariance):
                self.sv = t.std
            elif isinstance(t, DoorRows):
                row_ind_std, row_width_std = t.indentation_std, t.width_std
            elif isinstance(t, WallRelation):
                if getattr(t, "empty_uniform", False):  # templates_empty: -log(bins)
                    empty_d, empty_a = t.uniform_logp()
                dlo, dwidth = t.distance[0].lo, t.distance[0].width
                alo, awidth = t.angle[0].lo, t.angle[0].width
                self.dlogp = np.stack([h.logp for h in t.distance])
                self.alogp = np.stack([h.logp for h in t.angle])
        const = -0.5 * math.log(2 * math.pi)
        self.student_t = True if ind_nu > 0.0 else None
        self.p = (float(align_std), -math.log(align_std) + const, float(ind_mean),
                  1.0 / float(ind_std), float(ind_const), float(dlo),
                  1.0 / float(dwidth), float(self.dlogp.shape[1]), float(alo),
                  1.0 / float(awidth),
                  float(self.alogp.shape[1]), float(w[12]), float(w[13]),
                  float(w[18] + w[14] * empty_d + w[15] * empty_a),
                  float(w[19] + w[16] * empty_d + w[17] * empty_a), float(ind_nu),
                  float(row_ind_std), float(row_width_std), float(empty_d), float(empty_a))
        width = max(self.dlogp.shape[1], self.alogp.shape[1])
        ew = np.zeros((4, width))
        for j in range(2):
            ew[2 * j, : self.dlogp.shape[1]] = w[14 + 2 * j] * self.dlogp[j]
            ew[2 * j + 1, : self.alogp.shape[1]] = w[15 + 2 * j] * self.alogp[j]
        self.ew = ew
        m = inst.moments
        length = np.maximum(m[:, :1], 1e-300)
        self.moments = np.ascontiguousarray(np.concatenate(
            [m, m[:, 1:3] / length, m[:, 3:6] / length], axis=1))

    def recess_args(self) -> tuple:
        """The recess geometry arguments of :func:`run_sweeps` and ``use_recess``."""
        geo = self.inst.recess
        return geo.ends, geo.jambs, geo.ptr, geo.partner, geo.role, self.use_recess

    def __call__(self, labels: np.ndarray, uniforms: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        inst = self.inst
        n_sweeps = len(uniforms)
        trace = np.zeros((n_sweeps, inst.n), dtype=np.int8)
        feats = np.zeros((n_sweeps, layout.N_KERNEL))
        lab = np.ascontiguousarray(labels, dtype=np.int64)
        args = (lab, np.ascontiguousarray(uniforms, dtype=float), self.w, self.len_table,
                inst.a, inst.b, inst.phi, inst.log_lengths, inst.group, inst.outward,
                self.moments, inst.pairs, inst.nbr_ptr, inst.nbr_idx, inst.group_ptr,
                inst.group_members, self.p, self.dlogp, self.alogp, self.ew, self.sv,
                self.use_walls, self.reuse, *self.recess_args(), self.rows, self.student_t,
                trace, feats)
        ensure_compiled(args)
        run_sweeps(*args)
        labels[:] = lab
        return trace, feats[:, self.index]


def _notice_wanted() -> bool:
    """Print the compile notice on a terminal, or when ``ROMAP_COMPILE_NOTICE`` is 1 (0: never)."""
    setting = os.environ.get("ROMAP_COMPILE_NOTICE", "")
    if setting in ("0", "1"):
        return setting == "1"
    return bool(getattr(sys.stderr, "isatty", lambda: False)())


#: (dispatcher, rows is None, student_t is None) of each kernel variant known to be compiled or
#: loaded in this process (the dispatcher by identity: a test may replace it).
_compiled: set[tuple[object, bool, bool]] = set()


def ensure_compiled(args: tuple) -> None:
    """Compile or load :func:`run_sweeps` for these argument types with zero sweeps, printing
    one line to stderr if that takes longer than :data:`NOTICE_AFTER_S` (a cold cache).

    A warm cache is loaded by :func:`~romap.inference.kernel_load.load_cached` (without
    numba's registry refresh). Sweepers of models with the same door-rows and indentation
    families pass the same argument types, so one compiled signature serves them all; after
    the first it is remembered in a set (asking the dispatcher for its signatures costs more
    than a short chunk of sweeps)."""
    key = (run_sweeps, args[-4] is None, args[-3] is None)  # the rows and student_t arguments
    if key in _compiled:
        return
    empty = list(args)
    empty[0] = args[0].copy()
    empty[1], empty[-2], empty[-1] = args[1][:0], args[-2][:0], args[-1][:0]
    if load_cached(run_sweeps, tuple(empty)):  # compiled before, or a warm cache
        _compiled.add(key)
        return
    timer = None
    if _notice_wanted():
        timer = threading.Timer(NOTICE_AFTER_S, print, (COMPILE_NOTICE,),
                                {"file": sys.stderr, "flush": True})
        timer.daemon = True
        timer.start()
    try:
        run_sweeps(*empty)
        _compiled.add(key)
    finally:
        if timer is not None:
            timer.cancel()
