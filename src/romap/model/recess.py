"""Recess geometry of one labelling unit: which segments sit in a door recess, and their jambs.

A recessed door, as the extractor sees it, is a flat segment *behind* its side's wall line,
joined to the wall at one or both ends either by a short perpendicular segment (a *jamb*, the
recess's side; often only the one facing the robot's approach is long enough to be extracted)
or, when the jamb is not extracted, by a direct *step*: the end of a parallel segment of the
same Wall-object group lying in front of it. This module finds that shape from geometry alone,
so it does not depend on the labels (the template :class:`~romap.model.templates_recess.Recess`
and the kernel read the arrays; O(1) per label change).

For a segment ``k`` of group ``g`` (outward normal ``n_g``), an end ``e`` of ``k`` is a
*recess end* when a neighbour ``j`` (an endpoint within the neighbour radius of ``e``) is

* a **jamb** of ``k``: at least 60° to ``k``, at most :data:`MAX_JAMB` long and shorter than
  ``k``, its far end in front of ``e`` by a depth ``-(far_j - e) · n_g`` in
  [:data:`MIN_DEPTH`, :data:`MAX_DEPTH`]; or
* a **step**: in ``k``'s group, within 20° of ``k``, with ``k``'s end behind ``j``'s nearest
  end by a depth ``(e - e_j) · n_g`` in the same range.

All constants are fixed from geometry before any evaluation (the issue's recesses: 0-0.6 m
deep; a jamb as long as the recess is deep), not tuned on any map.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

#: |cos| of the angle between a jamb and its flat segment at most this (>= 60°).
PERPENDICULAR_COS = 0.5
#: |cos| of the angle between a step's two segments at least this (<= 20°).
PARALLEL_COS = float(np.cos(np.deg2rad(20.0)))
#: Longest jamb (metres): the deepest recess of the issue (0.6 m) plus endpoint noise.
MAX_JAMB = 0.8
#: Shallowest and deepest recess (metres) a jamb or step may indicate.
MIN_DEPTH, MAX_DEPTH = 0.05, 0.8


@dataclass(frozen=True)
class RecessGeometry:
    """Label-independent recess arrays of one unit of ``n`` segments.

    Attributes:
        ends: (n,) float, number of recess ends of each segment (0, 1 or 2).
        jambs: (M, 2) int64 ordered pairs ``(flat, jamb)``.
        ptr, partner, role: CSR lists of each segment's jamb pairs: ``partner`` the other
            segment, ``role`` 0 when the segment is the flat (``partner`` its jamb), 1 when it
            is the jamb (``partner`` its flat).
    """

    ends: np.ndarray
    jambs: np.ndarray
    ptr: np.ndarray
    partner: np.ndarray
    role: np.ndarray


def _nearest_ends(a: np.ndarray, b: np.ndarray, k: np.ndarray, j: np.ndarray):
    """For pairs (k, j): which end of k (0 = a, 1 = b) and of j are closest, and the distance."""
    ends = np.stack([a, b])  # (2, n, 2)
    d = np.stack([np.hypot(*(ends[ek, k] - ends[ej, j]).T) for ek in (0, 1) for ej in (0, 1)])
    best = np.argmin(d, axis=0)
    return best // 2, best % 2, d[best, np.arange(len(k))]


def recess_geometry(a: np.ndarray, b: np.ndarray, *, dirs: np.ndarray, lengths: np.ndarray,
                    group: np.ndarray, outward: np.ndarray, pairs: np.ndarray,
                    radius: float) -> RecessGeometry:
    """Recess ends and jamb pairs from a unit's segments (instance frame) and neighbour pairs."""
    n = len(a)
    k = np.concatenate([pairs[:, 0], pairs[:, 1]]).astype(np.int64)
    j = np.concatenate([pairs[:, 1], pairs[:, 0]]).astype(np.int64)
    flag = np.zeros((n, 2), dtype=bool)
    jamb_mask = np.zeros(len(k), dtype=bool)
    if len(k) and len(outward):
        g = group[k]
        ok = g >= 0
        normal = outward[np.maximum(g, 0)]
        ek, ej, dist = _nearest_ends(a, b, k, j)
        ends = np.stack([a, b])
        e = ends[ek, k]
        cos = np.abs(np.einsum("ij,ij->i", dirs[k], dirs[j]))
        far = ends[1 - ej, j]
        jamb_depth = -np.einsum("ij,ij->i", far - e, normal)
        step_depth = np.einsum("ij,ij->i", e - ends[ej, j], normal)
        in_range = ok & (dist <= radius)
        jamb_mask = (in_range & (cos <= PERPENDICULAR_COS) & (lengths[j] <= MAX_JAMB)
                     & (lengths[j] < lengths[k])
                     & (jamb_depth >= MIN_DEPTH) & (jamb_depth <= MAX_DEPTH))
        step = (in_range & (cos >= PARALLEL_COS) & (group[j] == g)
                & (step_depth >= MIN_DEPTH) & (step_depth <= MAX_DEPTH))
        hit = jamb_mask | step
        flag[k[hit], ek[hit]] = True
    jambs = np.stack([k[jamb_mask], j[jamb_mask]], axis=1).reshape(-1, 2)
    jambs = jambs[np.lexsort((jambs[:, 1], jambs[:, 0]))] if len(jambs) else jambs
    own = np.concatenate([jambs[:, 0], jambs[:, 1]])
    other = np.concatenate([jambs[:, 1], jambs[:, 0]])
    role = np.concatenate([np.zeros(len(jambs)), np.ones(len(jambs))]).astype(np.int64)
    order = np.lexsort((other, own))
    ptr = np.concatenate([[0], np.cumsum(np.bincount(own, minlength=n))]).astype(np.int64)
    return RecessGeometry(ends=flag.sum(axis=1).astype(float),
                          jambs=np.ascontiguousarray(jambs, dtype=np.int64), ptr=ptr,
                          partner=np.ascontiguousarray(other[order], dtype=np.int64),
                          role=np.ascontiguousarray(role[order], dtype=np.int64))


__all__ = ["MAX_DEPTH", "MAX_JAMB", "MIN_DEPTH", "RecessGeometry", "recess_geometry"]
