"""The numba Gibbs kernel for the built-in templates (same samples as the numpy reference).

Per step it needs one pass over the segments of the changed segment's side: the proposal that
flips Wall membership moves the side's Wall line, so every Door/Other/Wall term of that side is
recomputed under the moved line; the terms under the current line come from a per-side cache
``V`` (updated on acceptance, rebuilt from scratch at the start of each sweep together with the
Wall statistics, so no rounding drift accumulates). Compiled with ``cache=True``.

Side cache columns: alignment, indentation, distance D, angle D, distance O, angle O,
no-wall D, no-wall O, door count, Σ indentation, Σ indentation².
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
from romap.model.view import segment_angle
from romap.model.walls import N_STATS, line_from_stats

_line = njit(cache=True)(line_from_stats)
_draw = njit(cache=True)(draw_label)
_angle = njit(cache=True)(segment_angle)
N_SIDE = 11
_PAIR = layout.PAIR_INDEX
# params: align_std, ind_mean, ind_std, var_std, dist_lo, dist_width, ang_lo, ang_width
N_PARAMS = 8


@njit(cache=True)
def _bin(x: float, lo: float, width: float, nb: int) -> int:
    j = math.floor((x - lo) / width)
    if j < 0:
        return 0
    if j > nb - 1:
        return nb - 1
    return int(j)


@njit(cache=True)
def _own(i, lab, has, nx, ny, c, a, b, dirs, side, prm, dlogp, alogp, v):
    """Add segment i's wall-dependent terms (label ``lab``, line ``n·p = c``) to ``v``."""
    if lab == 0:
        if has and side[i] >= 0:
            da = nx * a[i, 0] + ny * a[i, 1] - c
            db = nx * b[i, 0] + ny * b[i, 1] - c
            msd = (da * da + da * db + db * db) / 3.0
            s = prm[0]
            v[0] += -msd / (2.0 * s * s) - math.log(s) - 0.5 * math.log(2.0 * math.pi)
        return
    if not has:
        v[5 + lab] += 1.0
        return
    da = nx * a[i, 0] + ny * a[i, 1] - c
    db = nx * b[i, 0] + ny * b[i, 1] - c
    mid = 0.5 * (da + db)
    ang = _angle(dirs[i, 0], dirs[i, 1], nx, ny)
    j = lab - 1
    v[2 + 2 * j] += dlogp[j, _bin(mid, prm[4], prm[5], dlogp.shape[1])]
    v[3 + 2 * j] += alogp[j, _bin(ang, prm[6], prm[7], alogp.shape[1])]
    if lab == 1:
        ind = min(abs(da), abs(db))
        z = (ind - prm[1]) / prm[2]
        v[1] += -0.5 * z * z - math.log(prm[2]) - 0.5 * math.log(2.0 * math.pi)
        v[8] += 1.0
        v[9] += ind
        v[10] += ind * ind


@njit(cache=True)
def _side_pass(s, skip, labels, has, nx, ny, c, a, b, dirs, side, side_ptr, members, prm,
               dlogp, alogp, v):
    v[:] = 0.0
    for t in range(side_ptr[s], side_ptr[s + 1]):
        i = members[t]
        if i != skip:
            _own(i, labels[i], has, nx, ny, c, a, b, dirs, side, prm, dlogp, alogp, v)


@njit(cache=True)
def _variance(n, s1, s2, std):
    if n < 0.5:
        return 0.0
    return -0.5 * max(0.0, s2 - s1 * s1 / n) / (std * std)


@njit(cache=True)
def _side_energy(v, other, w, prm):
    e = w[12] * v[0] + w[13] * v[1] + w[14] * v[2] + w[15] * v[3] + w[16] * v[4]
    e += w[17] * v[5] + w[18] * v[6] + w[19] * v[7]
    e += w[20] * _variance(v[8] + other[8], v[9] + other[9], v[10] + other[10], prm[3])
    return e


@njit(cache=True)
def _sync(labels, moments, side, outward, side_ptr, members, a, b, dirs, prm, dlogp, alogp,
          stats, lines, has, cache):
    """Rebuild the Wall statistics, lines and side caches from the labels."""
    stats[:, :] = 0.0
    for s in range(2):
        for t in range(side_ptr[s], side_ptr[s + 1]):
            i = members[t]
            if labels[i] == 0:
                stats[s, 0] += 1.0
                for q in range(6):
                    stats[s, 1 + q] += moments[i, q]
        has[s] = stats[s, 0] > 0.5
        if has[s]:
            nx, ny, c = _line(stats[s], outward[s, 0], outward[s, 1])
            lines[s, 0], lines[s, 1], lines[s, 2] = nx, ny, c
        _side_pass(s, -1, labels, has[s], lines[s, 0], lines[s, 1], lines[s, 2], a, b, dirs,
                   side, side_ptr, members, prm, dlogp, alogp, cache[s])


@njit(cache=True)
def _features(labels, len_table, pairs, side, cache, prm, out):
    """The kernel-layout feature vector of the current state (``cache`` freshly synced)."""
    out[:] = 0.0
    for i in range(labels.shape[0]):
        out[labels[i]] += 1.0
        out[3 + labels[i]] += len_table[i, labels[i]]
        if side[i] < 0 and labels[i] > 0:
            out[17 + labels[i]] += 1.0
    for p in range(pairs.shape[0]):
        out[6 + _PAIR[labels[pairs[p, 0]], labels[pairs[p, 1]]]] += 1.0
    for s in range(2):
        v = cache[s]
        out[12] += v[0]
        out[13] += v[1]
        for q in range(4):
            out[14 + q] += v[2 + q]
        out[18] += v[6]
        out[19] += v[7]
    c0, c1 = cache[0], cache[1]
    out[20] = _variance(c0[8] + c1[8], c0[9] + c1[9], c0[10] + c1[10], prm[3])


@njit(cache=True)
def run_sweeps(labels, uniforms, w, len_table, a, b, dirs, side, outward, moments, pairs,
               nbr_ptr, nbr_idx, side_ptr, members, prm, dlogp, alogp, use_walls, trace,
               feats):
    """Systematic-scan sweeps; see :func:`romap.inference.reference.reference_sweeps`."""
    n = labels.shape[0]
    stats = np.zeros((2, 7))
    alt = np.zeros(7)
    lines = np.zeros((2, 3))
    has = np.zeros(2, dtype=np.bool_)
    cache = np.zeros((2, N_SIDE))
    v_cur = np.zeros(N_SIDE)
    v_alt = np.zeros(N_SIDE)
    v_lab = np.zeros((3, N_SIDE))
    e = np.zeros(3)
    for sweep in range(uniforms.shape[0]):
        if use_walls:
            _sync(labels, moments, side, outward, side_ptr, members, a, b, dirs, prm, dlogp,
                  alogp, stats, lines, has, cache)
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
                e[1] += w[18]
                e[2] += w[19]
            elif use_walls:
                sign = -1.0 if cur == 0 else 1.0
                alt[0] = stats[s, 0] + sign
                for q in range(6):
                    alt[1 + q] = stats[s, 1 + q] + sign * moments[k, q]
                alt_has = alt[0] > 0.5
                if alt_has:
                    anx, any_, ac = _line(alt, outward[s, 0], outward[s, 1])
                _side_pass(s, k, labels, alt_has, anx, any_, ac, a, b, dirs, side, side_ptr,
                           members, prm, dlogp, alogp, v_alt)
                v_cur[:] = 0.0
                _own(k, cur, has[s], lines[s, 0], lines[s, 1], lines[s, 2], a, b, dirs, side,
                     prm, dlogp, alogp, v_cur)
                for q in range(N_SIDE):
                    v_cur[q] = cache[s, q] - v_cur[q]
                for lab in range(3):
                    if (lab == 0) == (cur == 0):
                        v_lab[lab, :] = v_cur
                        _own(k, lab, has[s], lines[s, 0], lines[s, 1], lines[s, 2], a, b,
                             dirs, side, prm, dlogp, alogp, v_lab[lab])
                    else:
                        v_lab[lab, :] = v_alt
                        _own(k, lab, alt_has, anx, any_, ac, a, b, dirs, side, prm, dlogp,
                             alogp, v_lab[lab])
                    e[lab] += _side_energy(v_lab[lab], cache[1 - s], w, prm)
            new = _draw(e[0], e[1], e[2], uniforms[sweep, k])
            if new != cur:
                labels[k] = new
                if use_walls and s >= 0:
                    if (new == 0) != (cur == 0):
                        stats[s, :] = alt
                        has[s] = alt_has
                        lines[s, 0], lines[s, 1], lines[s, 2] = anx, any_, ac
                    cache[s, :] = v_lab[new]
        if use_walls:
            _sync(labels, moments, side, outward, side_ptr, members, a, b, dirs, prm, dlogp,
                  alogp, stats, lines, has, cache)
        for i in range(n):
            trace[sweep, i] = labels[i]
        _features(labels, len_table, pairs, side, cache, prm, feats[sweep])


class KernelSweeper:
    """Packs a model and one hallway into arrays and runs :func:`run_sweeps` on them."""

    def __init__(self, model: RomapModel, inst: HallwayInstance) -> None:
        from romap.model.view import LabelView  # noqa: PLC0415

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
        view = LabelView.create(inst, np.zeros(inst.n, dtype=np.int64))
        self.len_table = np.zeros((inst.n, 3))
        self.prm = np.array([0.03, 0.1, 0.1, 0.05, -2.0, 0.1, 0.0, 0.2])
        self.dlogp = np.zeros((2, 1))
        self.alogp = np.zeros((2, 1))
        names = {t.name: t for t in model.templates}
        if "length" in names:
            self.len_table = np.ascontiguousarray(names["length"].table(view))  # type: ignore[attr-defined]
        if "wall_alignment" in names:
            self.prm[0] = names["wall_alignment"].std  # type: ignore[attr-defined]
        if "door_indentation" in names:
            g = names["door_indentation"].model  # type: ignore[attr-defined]
            self.prm[1], self.prm[2] = g.mean, g.std
        if "indentation_variance" in names:
            self.prm[3] = names["indentation_variance"].std  # type: ignore[attr-defined]
        if "wall_relation" in names:
            rel = names["wall_relation"]
            self.prm[4], self.prm[5] = rel.distance[0].lo, rel.distance[0].width  # type: ignore[attr-defined]
            self.prm[6], self.prm[7] = rel.angle[0].lo, rel.angle[0].width  # type: ignore[attr-defined]
            self.dlogp = np.stack([h.logp for h in rel.distance])  # type: ignore[attr-defined]
            self.alogp = np.stack([h.logp for h in rel.angle])  # type: ignore[attr-defined]

    def __call__(self, labels: np.ndarray, uniforms: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        inst = self.inst
        n_sweeps = len(uniforms)
        trace = np.zeros((n_sweeps, inst.n), dtype=np.int8)
        feats = np.zeros((n_sweeps, layout.N_KERNEL))
        lab = np.ascontiguousarray(labels, dtype=np.int64)
        run_sweeps(lab, np.ascontiguousarray(uniforms, dtype=float), self.w, self.len_table,
                   inst.a, inst.b, inst.dirs, inst.side, inst.outward, inst.moments,
                   inst.pairs, inst.nbr_ptr, inst.nbr_idx, inst.side_ptr, inst.side_members,
                   self.prm, self.dlogp, self.alogp, self.use_walls, trace, feats)
        labels[:] = lab
        return trace, feats[:, self.index]


assert N_STATS == 7
