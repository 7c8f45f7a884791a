"""The numba Gibbs kernel for the built-in templates (same samples as the numpy reference).

A step at segment ``k`` on side ``s`` needs one pass over the other segments of side ``s``: the
alternatives that flip ``k``'s Wall membership move the side's Wall line, so every
wall-dependent term of that side is re-evaluated under the moved line. Terms under the current
line come from a per-side cache (linear energy, door count, Σ indentation, Σ indentation²),
updated on acceptance and rebuilt from scratch with the Wall statistics at the start of every
sweep, so no rounding drift accumulates. The hot loop calls only scalar functions (no array
arguments, hence no reference counting). Feature vectors are recomputed from scratch after each
sweep. Everything is compiled with ``cache=True`` so a second process starts fast.
"""

# numba kernels take flat positional arrays by design.
# ruff: noqa: PLR0917

from __future__ import annotations

import math

import numpy as np
from numba import njit

from romap.inference.draw import draw_label
from romap.model import layout
from romap.model.instance import HallwayInstance
from romap.model.model import RomapModel
from romap.model.templates_local import SegmentLength
from romap.model.templates_wall import (
    DoorIndentation,
    IndentationVariance,
    WallAlignment,
    WallRelation,
)
from romap.model.view import LabelView, angle_thresholds
from romap.model.walls import line_from_moments

_line = njit(cache=True)(line_from_moments)
_draw = njit(cache=True)(draw_label)
_PAIR = layout.PAIR_INDEX
#: Returned as the distance bin of a Door/Other whose side has no Wall object.
_NO_WALL = -2


@njit(cache=True)
def _bin(x, lo, width, nb):
    j = math.floor((x - lo) / width)
    if j < 0:
        return 0
    if j > nb - 1:
        return nb - 1
    return int(j)


@njit(cache=True)
def _seg(lab, has, ax, ay, bx, by, dx, dy, nx, ny, c, p):
    """Wall-dependent terms of one segment: (alignment, indentation log-lik, indentation,
    distance bin, |sin|, |cos| of the angle to the line); distance bin -1 for Walls,
    ``_NO_WALL`` without a Wall line.

    ``p`` = (align std, align const, ind mean, ind std, ind const, dist lo, dist width,
    dist bins, unused, unused, unused, then the weights read by :func:`_energy`).
    """
    if lab == 0:
        if not has:
            return 0.0, 0.0, 0.0, -1, 0.0, 0.0
        da = nx * ax + ny * ay - c
        db = nx * bx + ny * by - c
        msd = (da * da + da * db + db * db) / 3.0
        return -msd / (2.0 * p[0] ** 2) + p[1], 0.0, 0.0, -1, 0.0, 0.0
    if not has:
        return 0.0, 0.0, 0.0, _NO_WALL, 0.0, 0.0
    da = nx * ax + ny * ay - c
    db = nx * bx + ny * by - c
    dbin = _bin(0.5 * (da + db), p[5], p[6], int(p[7]))
    dn = abs(dx * nx + dy * ny)
    dt = abs(dx * ny - dy * nx)
    if lab == 1:
        ind = min(abs(da), abs(db))
        z = (ind - p[2]) / p[3]
        return 0.0, -0.5 * z * z + p[4], ind, dbin, dn, dt
    return 0.0, 0.0, 0.0, dbin, dn, dt


@njit(cache=True)
def _abin(dn, dt, ace, ase):
    """Angle bin: number of inner edges reached (see ``romap.model.view.angle_thresholds``)."""
    j = 0
    for q in range(ace.shape[0]):
        if dn * ace[q] >= dt * ase[q]:
            j += 1
    return j


@njit(cache=True)
def _variance(n, s1, s2, std):
    if n < 0.5:
        return 0.0
    return -0.5 * max(0.0, s2 - s1 * s1 / n) / (std * std)


@njit(cache=True)
def _side_terms(s, labels, has, nx, ny, c, a, b, dirs, side_ptr, members, p, dlogp, alogp,
                ace, ase, out):
    """Add the features of all segments on side ``s`` to the kernel-layout vector ``out``;
    return the door statistics (n, Σ ind, Σ ind²)."""
    nd = s1 = s2 = 0.0
    for t in range(side_ptr[s], side_ptr[s + 1]):
        i = members[t]
        li = labels[i]
        al, il, ind, dbin, dn, dt = _seg(li, has, a[i, 0], a[i, 1], b[i, 0], b[i, 1], dirs[i, 0],
                                       dirs[i, 1], nx, ny, c, p)
        if li == 0:
            out[12] += al
        elif dbin == _NO_WALL:
            out[17 + li] += 1.0
        else:
            out[12 + 2 * li] += dlogp[li - 1, dbin]
            out[13 + 2 * li] += alogp[li - 1, _abin(dn, dt, ace, ase)]
            if li == 1:
                out[13] += il
                nd += 1.0
                s1 += ind
                s2 += ind * ind
    return nd, s1, s2


@njit(cache=True)
def _features(labels, len_table, pairs, side, lines, has, a, b, dirs, side_ptr, members, p,
              dlogp, alogp, ace, ase, sv, use_walls, out):
    """The kernel-layout feature vector of a labelling (Wall statistics already synced)."""
    out[:] = 0.0
    for i in range(labels.shape[0]):
        out[labels[i]] += 1.0
        out[3 + labels[i]] += len_table[i, labels[i]]
        if side[i] < 0 and labels[i] > 0:
            out[17 + labels[i]] += 1.0
    for q in range(pairs.shape[0]):
        out[6 + _PAIR[labels[pairs[q, 0]], labels[pairs[q, 1]]]] += 1.0
    if use_walls:
        n0, a0, b0 = _side_terms(0, labels, has[0], lines[0, 0], lines[0, 1], lines[0, 2], a, b,
                                 dirs, side_ptr, members, p, dlogp, alogp, ace, ase, out)
        n1, a1, b1 = _side_terms(1, labels, has[1], lines[1, 0], lines[1, 1], lines[1, 2], a, b,
                                 dirs, side_ptr, members, p, dlogp, alogp, ace, ase, out)
        out[20] = _variance(n0 + n1, a0 + a1, b0 + b1, sv)


@njit(cache=True)
def _sync(labels, moments, outward, side_ptr, members, geo, p, ew, ace, ase, stats, lines,
          has, cache):
    """Rebuild Wall statistics, lines and the per-side energy caches from the labels.

    ``ew`` = weighted tables (distance D, angle D, distance O, angle O) stacked (4, bins) and
    ``cache[s]`` = (linear energy, doors, Σ ind, Σ ind²). Weights ``wv`` sit in ``p[11:]``.
    """
    for s in range(2):
        stats[s, :] = 0.0
        for t in range(side_ptr[s], side_ptr[s + 1]):
            i = members[t]
            if labels[i] == 0:
                stats[s, 0] += 1.0
                for q in range(6):
                    stats[s, 1 + q] += moments[i, q]
        has[s] = stats[s, 0] > 0.5
        if has[s]:
            nx, ny, c = _line(stats[s, 1], stats[s, 2], stats[s, 3], stats[s, 4], stats[s, 5],
                              stats[s, 6], outward[s, 0], outward[s, 1])
            lines[s, 0], lines[s, 1], lines[s, 2] = nx, ny, c
        e, nd, s1, s2 = _energy_pass(s, -1, labels, has[s], lines[s, 0], lines[s, 1],
                                     lines[s, 2], geo, side_ptr, members, p, ew, ace, ase)
        cache[s, 0], cache[s, 1], cache[s, 2], cache[s, 3] = e, nd, s1, s2


@njit(cache=True)
def _energy(li, al, il, dbin, look, p):
    """Weighted wall-dependent energy of one segment's terms (weights in ``p[11:15]``:
    alignment, indentation, no-wall D, no-wall O)."""
    if li == 0:
        return p[11] * al
    if dbin == _NO_WALL:
        return p[12 + li]
    if li == 1:
        return look + p[12] * il
    return look


@njit(cache=True)
def _energy_pass(s, skip, labels, has, nx, ny, c, geo, side_ptr, members, p, ew, ace, ase):
    """Linear wall-dependent energy and door statistics of side ``s`` (segment ``skip``
    excluded) under the line ``n·p = c``. ``geo`` rows are the side members' geometry."""
    ea = nd = s1 = s2 = 0.0
    for t in range(side_ptr[s], side_ptr[s + 1]):
        i = members[t]
        if i == skip:
            continue
        li = labels[i]
        al, il, ind, dbin, dn, dt = _seg(li, has, geo[t, 0], geo[t, 1], geo[t, 2], geo[t, 3],
                                         geo[t, 4], geo[t, 5], nx, ny, c, p)
        look = ew[2 * li - 2, dbin] + ew[2 * li - 1, _abin(dn, dt, ace, ase)] \
            if dbin >= 0 else 0.0
        ea += _energy(li, al, il, dbin, look, p)
        if li == 1 and dbin >= 0:
            nd += 1.0
            s1 += ind
            s2 += ind * ind
    return ea, nd, s1, s2


@njit(cache=True)
def run_sweeps(labels, uniforms, w, len_table, a, b, dirs, side, outward, moments, pairs,
               nbr_ptr, nbr_idx, side_ptr, members, geo, p, dlogp, alogp, ew, ace, ase, sv,
               use_walls, trace, feats):
    """Systematic-scan sweeps; see :func:`romap.inference.reference.reference_sweeps`.

    ``w`` kernel-layout weights, ``p`` scalar parameters (see :func:`_seg`, then the weights
    of alignment, indentation, no-wall D, no-wall O), ``sv`` the variance template's std.
    """
    n = labels.shape[0]
    stats = np.zeros((2, 7))
    lines = np.zeros((2, 3))
    has = np.zeros(2, dtype=np.bool_)
    cache = np.zeros((2, 4))
    new_cache = np.zeros((3, 4))
    e = np.zeros(3)
    wv = w[20]
    for sweep in range(uniforms.shape[0]):
        if use_walls:
            _sync(labels, moments, outward, side_ptr, members, geo, p, ew, ace, ase, stats,
                  lines, has, cache)
        for k in range(n):
            cur = labels[k]
            for lab in range(3):
                e[lab] = w[lab] + w[3 + lab] * len_table[k, lab]
            for t in range(nbr_ptr[k], nbr_ptr[k + 1]):
                yj = labels[nbr_idx[t]]
                for lab in range(3):
                    e[lab] += w[6 + _PAIR[lab, yj]]
            s = side[k]
            alt_has = False
            anx = any_ = ac = 0.0
            if use_walls and s < 0:
                e[1] += p[13]
                e[2] += p[14]
            elif use_walls:
                sign = -1.0 if cur == 0 else 1.0
                cnt = stats[s, 0] + sign
                alt_has = cnt > 0.5
                if alt_has:
                    anx, any_, ac = _line(
                        stats[s, 1] + sign * moments[k, 0], stats[s, 2] + sign * moments[k, 1],
                        stats[s, 3] + sign * moments[k, 2], stats[s, 4] + sign * moments[k, 3],
                        stats[s, 5] + sign * moments[k, 4], stats[s, 6] + sign * moments[k, 5],
                        outward[s, 0], outward[s, 1])
                # the other segments of the side under the moved line
                ea, nd, s1, s2 = _energy_pass(s, k, labels, alt_has, anx, any_, ac, geo,
                                              side_ptr, members, p, ew, ace, ase)
                # the other segments under the current line: cache minus k's own terms
                al, il, ind, dbin, dn, dt = _seg(cur, has[s], a[k, 0], a[k, 1], b[k, 0], b[k, 1],
                                               dirs[k, 0], dirs[k, 1], lines[s, 0],
                                               lines[s, 1], lines[s, 2], p)
                look = (ew[2 * cur - 2, dbin] + ew[2 * cur - 1, _abin(dn, dt, ace, ase)]
                        if dbin >= 0 else 0.0)
                door = 1.0 if cur == 1 and dbin >= 0 else 0.0
                ec = cache[s, 0] - _energy(cur, al, il, dbin, look, p)
                nc = cache[s, 1] - door
                c1 = cache[s, 2] - door * ind
                c2 = cache[s, 3] - door * ind * ind
                o = 1 - s
                for lab in range(3):
                    same = (lab == 0) == (cur == 0)
                    if lab == cur:
                        for q in range(4):
                            new_cache[lab, q] = cache[s, q]
                        e[lab] += cache[s, 0] + wv * _variance(
                            cache[s, 1] + cache[o, 1], cache[s, 2] + cache[o, 2],
                            cache[s, 3] + cache[o, 3], sv)
                        continue
                    if same:
                        hh, lx, ly, lc = has[s], lines[s, 0], lines[s, 1], lines[s, 2]
                        base_e, base_n, base_1, base_2 = ec, nc, c1, c2
                    else:
                        hh, lx, ly, lc = alt_has, anx, any_, ac
                        base_e, base_n, base_1, base_2 = ea, nd, s1, s2
                    al, il, ind, dbin, dn, dt = _seg(lab, hh, a[k, 0], a[k, 1], b[k, 0], b[k, 1],
                                                   dirs[k, 0], dirs[k, 1], lx, ly, lc, p)
                    look = (ew[2 * lab - 2, dbin] + ew[2 * lab - 1, _abin(dn, dt, ace, ase)]
                            if dbin >= 0 else 0.0)
                    door = 1.0 if lab == 1 and dbin >= 0 else 0.0
                    new_cache[lab, 0] = base_e + _energy(lab, al, il, dbin, look, p)
                    new_cache[lab, 1] = base_n + door
                    new_cache[lab, 2] = base_1 + door * ind
                    new_cache[lab, 3] = base_2 + door * ind * ind
                    e[lab] += new_cache[lab, 0] + wv * _variance(
                        new_cache[lab, 1] + cache[o, 1], new_cache[lab, 2] + cache[o, 2],
                        new_cache[lab, 3] + cache[o, 3], sv)
            new = _draw(e[0], e[1], e[2], uniforms[sweep, k])
            if new != cur:
                labels[k] = new
                if use_walls and s >= 0:
                    if (new == 0) != (cur == 0):
                        sign = -1.0 if cur == 0 else 1.0
                        stats[s, 0] += sign
                        for q in range(6):
                            stats[s, 1 + q] += sign * moments[k, q]
                        has[s] = alt_has
                        lines[s, 0], lines[s, 1], lines[s, 2] = anx, any_, ac
                    for q in range(4):
                        cache[s, q] = new_cache[new, q]
        if use_walls:
            _sync(labels, moments, outward, side_ptr, members, geo, p, ew, ace, ase, stats,
                  lines, has, cache)
        for i in range(n):
            trace[sweep, i] = labels[i]
        _features(labels, len_table, pairs, side, lines, has, a, b, dirs, side_ptr, members,
                  p, dlogp, alogp, ace, ase, sv, use_walls, feats[sweep])


class KernelSweeper:
    """Packs a model and one hallway into arrays and runs :func:`run_sweeps` on them."""

    def __init__(self, model: RomapModel, inst: HallwayInstance) -> None:
        self.inst = inst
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
        self.len_table = np.zeros((inst.n, 3))
        align_std, ind_mean, ind_std, self.sv = 0.03, 0.1, 0.1, 0.05
        dlo, dwidth, alo, awidth = -2.0, 0.1, 0.0, 0.2
        self.dlogp, self.alogp = np.zeros((2, 1)), np.zeros((2, 1))
        for t in model.templates:
            if isinstance(t, SegmentLength):
                view = LabelView.create(inst, np.zeros(inst.n, dtype=np.int64))
                self.len_table = np.ascontiguousarray(t.table(view))
            elif isinstance(t, WallAlignment):
                align_std = t.std
            elif isinstance(t, DoorIndentation):
                ind_mean, ind_std = t.model.mean, t.model.std
            elif isinstance(t, IndentationVariance):
                self.sv = t.std
            elif isinstance(t, WallRelation):
                dlo, dwidth = t.distance[0].lo, t.distance[0].width
                alo, awidth = t.angle[0].lo, t.angle[0].width
                self.dlogp = np.stack([h.logp for h in t.distance])
                self.alogp = np.stack([h.logp for h in t.angle])
        self.ace, self.ase = angle_thresholds(alo, awidth, self.alogp.shape[1])
        const = -0.5 * math.log(2 * math.pi)
        self.p = (float(align_std), -math.log(align_std) + const, float(ind_mean),
                  float(ind_std), -math.log(ind_std) + const, float(dlo), float(dwidth),
                  float(self.dlogp.shape[1]), float(alo), float(awidth),
                  float(self.alogp.shape[1]), float(w[12]), float(w[13]), float(w[18]),
                  float(w[19]))
        width = max(self.dlogp.shape[1], self.alogp.shape[1])
        ew = np.zeros((4, width))
        for j in range(2):
            ew[2 * j, : self.dlogp.shape[1]] = w[14 + 2 * j] * self.dlogp[j]
            ew[2 * j + 1, : self.alogp.shape[1]] = w[15 + 2 * j] * self.alogp[j]
        self.ew = ew
        m = inst.side_members
        self.geo = np.ascontiguousarray(np.concatenate([inst.a[m], inst.b[m], inst.dirs[m]],
                                                       axis=1))

    def __call__(self, labels: np.ndarray, uniforms: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        inst = self.inst
        n_sweeps = len(uniforms)
        trace = np.zeros((n_sweeps, inst.n), dtype=np.int8)
        feats = np.zeros((n_sweeps, layout.N_KERNEL))
        lab = np.ascontiguousarray(labels, dtype=np.int64)
        run_sweeps(lab, np.ascontiguousarray(uniforms, dtype=float), self.w, self.len_table,
                   inst.a, inst.b, inst.dirs, inst.side, inst.outward, inst.moments,
                   inst.pairs, inst.nbr_ptr, inst.nbr_idx, inst.side_ptr, inst.side_members,
                   self.geo, self.p, self.dlogp, self.alogp, self.ew, self.ace, self.ase, self.sv,
                   self.use_walls, trace, feats)
        labels[:] = lab
        return trace, feats[:, self.index]
