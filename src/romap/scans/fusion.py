"""Fusion of per-scan lines into one segment map.

Two lines are *compatible* when

* they are near-parallel (``angle_tolerance``; a line past it still qualifies against one at
  least three times longer and at least 1 m long when its turn across its own length is at
  most twice ``offset_tolerance``, since a short line's angle is noisy), the
  end points of the shorter lie within ``offset_tolerance`` of the longer's line, and their
  extents along the longer line overlap or leave a gap of at most ``gap_tolerance``; or
* they are near-parallel, within ``overlap_offset_tolerance`` of each other and overlap along the
  line by at least ``overlap_fraction`` of the shorter: side-by-side copies of one surface from
  slightly misaligned scans. A recessed door only touches its wall's ends, so it stays apart.

Compatible lines are joined by union-find; every group becomes one segment refitted by total
least squares to all the points of its members (from their summed sufficient statistics), its end
points the extent of the members' support projected on the fitted line. The grouping is run twice
(``passes``): the second pass joins fused segments that became compatible once refitted.

Candidate pairs come from a hash grid: every line is entered in each square cell (``cell_size``)
its tolerance-expanded bounding box touches, in its angle bin and both neighbouring angle bins
(bins two angle tolerances wide), so that any pair within two angle tolerances shares a grid key.
Only lines with the same key are compared, and pairs already in one group are skipped, which keeps
the work near linear in the number of lines.
"""

from __future__ import annotations

from dataclasses import dataclass

import numba
import numpy as np

from romap.scans.extract import ScanLines
from romap.segment_map import NO_HALLWAY, SegmentMap


@dataclass(frozen=True)
class FusionParams:
    """Parameters of fusion across scans (metres, radians, counts).

    Attributes:
        angle_tolerance: largest angle between compatible lines (rad). Default 5 degrees.
        offset_tolerance: largest distance of the shorter line's end points from the longer
            line (m). Default 0.06.
        gap_tolerance: largest gap along the line between compatible lines (m); must stay below
            a door width so that walls either side of an open door stay apart. Default 0.15.
        overlap_offset_tolerance: lines farther apart than ``offset_tolerance`` but within this
            are still compatible when they overlap along the line by at least
            ``overlap_fraction`` of the shorter one: copies of one surface from slightly
            misaligned scans; a recessed door only touches its wall's ends and stays apart (m).
            Default 0.12.
        overlap_fraction: see ``overlap_offset_tolerance``. Default 0.5.
        cell_size: side of the hash-grid cells (m); only affects speed. Default 1.0.
        passes: grouping passes; the second joins refitted segments. Default 2.
        min_scans: fused segments seen in fewer scans are dropped (moving people, noise).
            Default 2.
        min_points: fused segments with fewer points are dropped. Default 10.
        min_length: fused segments shorter than this are dropped (m). Default 0.2.
    """

    angle_tolerance: float = float(np.deg2rad(5.0))
    offset_tolerance: float = 0.06
    gap_tolerance: float = 0.15
    overlap_offset_tolerance: float = 0.12
    overlap_fraction: float = 0.5
    cell_size: float = 1.0
    passes: int = 2
    min_scans: int = 2
    min_points: int = 10
    min_length: float = 0.2


@numba.njit(cache=True)
def _find(parent: np.ndarray, i: int) -> int:
    root = i
    while parent[root] != root:
        root = parent[root]
    while parent[i] != root:
        nxt = parent[i]
        parent[i] = root
        i = nxt
    return root


@numba.njit(cache=True)
def _compatible(starts, ends, lengths, i, j, cos_tol, offset_tol, gap_tol,  # noqa: PLR0917
                overlap_offset_tol, overlap_fraction) -> bool:
    if lengths[i] < lengths[j]:
        i, j = j, i
    li = lengths[i]
    if li <= 0.0:
        return False
    dx = (ends[i, 0] - starts[i, 0]) / li
    dy = (ends[i, 1] - starts[i, 1]) / li
    lj = lengths[j]
    parallel = True
    if lj > 0.0:
        ex = (ends[j, 0] - starts[j, 0]) / lj
        ey = (ends[j, 1] - starts[j, 1]) / lj
        parallel = abs(dx * ex + dy * ey) >= cos_tol
        # A short line's angle is noisy: past the angle tolerance it may still join a line at
        # least three times and 1 m longer when its turn across its own length stays within
        # twice the offset tolerance (short lines among themselves could chain wall to door).
        if not parallel and (li < max(3.0 * lj, 1.0)
                             or abs(dx * ey - dy * ex) * lj > 2.0 * offset_tol):
            return False
    ax = starts[j, 0] - starts[i, 0]
    ay = starts[j, 1] - starts[i, 1]
    bx = ends[j, 0] - starts[i, 0]
    by = ends[j, 1] - starts[i, 1]
    offset = max(abs(-ax * dy + ay * dx), abs(-bx * dy + by * dx))
    ta = ax * dx + ay * dy
    tb = bx * dx + by * dy
    lo = min(ta, tb)
    hi = max(ta, tb)
    if offset <= offset_tol:
        return max(lo - li, -hi) <= gap_tol
    # Side by side copies of one surface (scans slightly misaligned): overlapping, a bit apart.
    overlap = min(hi, li) - max(lo, 0.0)
    return (parallel and offset <= overlap_offset_tol
            and overlap >= overlap_fraction * max(lj, 1e-12))


@numba.njit(cache=True)
def _union_groups(keys, members, starts, ends, lengths, cos_tol, offset_tol, gap_tol,  # noqa: PLR0917
                  overlap_offset_tol, overlap_fraction, n):
    """Union-find over lines sharing a grid key (entries sorted by key)."""
    parent = np.arange(n)
    m = len(keys)
    a = 0
    while a < m:
        b = a
        while b < m and keys[b] == keys[a]:
            b += 1
        for p in range(a, b):
            i = members[p]
            for q in range(p + 1, b):
                j = members[q]
                ri = _find(parent, i)
                rj = _find(parent, j)
                if ri == rj:
                    continue
                if _compatible(starts, ends, lengths, i, j, cos_tol, offset_tol, gap_tol,
                               overlap_offset_tol, overlap_fraction):
                    parent[max(ri, rj)] = min(ri, rj)
        a = b
    for i in range(n):
        parent[i] = _find(parent, i)
    return parent


def _grid_entries(starts: np.ndarray, ends: np.ndarray, p: FusionParams) -> tuple:
    """(keys, line indices) of every grid cell / angle bin a line is entered in."""
    n = len(starts)
    reach = max(p.offset_tolerance, p.gap_tolerance, p.overlap_offset_tolerance)
    lo = np.minimum(starts, ends) - reach
    hi = np.maximum(starts, ends) + reach
    origin = lo.min(axis=0) if n else np.zeros(2)
    c0 = np.floor((lo - origin) / p.cell_size).astype(np.int64)
    c1 = np.floor((hi - origin) / p.cell_size).astype(np.int64)
    n_y = int(c1[:, 1].max()) + 1 if n else 1
    bin_width = 2.0 * p.angle_tolerance
    n_bins = max(int(np.floor(np.pi / bin_width)), 1)
    bin_width = np.pi / n_bins
    vec = ends - starts
    theta = np.mod(np.arctan2(vec[:, 1], vec[:, 0]), np.pi)
    pos = theta / bin_width
    own = np.minimum(np.floor(pos).astype(np.int64), n_bins - 1)
    span_x = c1[:, 0] - c0[:, 0] + 1
    span_y = c1[:, 1] - c0[:, 1] + 1
    n_cells = span_x * span_y
    line = np.repeat(np.arange(n), n_cells)
    offset = np.arange(len(line)) - np.repeat(np.cumsum(n_cells) - n_cells, n_cells)
    cx = c0[line, 0] + offset % span_x[line]
    cy = c0[line, 1] + offset // span_x[line]
    cell = cx * n_y + cy
    keys = np.concatenate([cell * n_bins + (own[line] + k) % n_bins for k in (-1, 0, 1)])
    members = np.concatenate([line, line, line])
    order = np.argsort(keys, kind="stable")
    return keys[order], members[order]


def _tls_from_moments(counts: np.ndarray, moments: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(centroids (G, 2), unit directions (G, 2)) of the TLS lines of summed statistics."""
    n = counts.astype(float)
    cx = moments[:, 0] / n
    cy = moments[:, 1] / n
    sxx = moments[:, 2] / n - cx * cx
    sxy = moments[:, 3] / n - cx * cy
    syy = moments[:, 4] / n - cy * cy
    theta = 0.5 * np.arctan2(2.0 * sxy, sxx - syy)
    return np.stack([cx, cy], axis=1), np.stack([np.cos(theta), np.sin(theta)], axis=1)


def _group(lines: ScanLines, groups: np.ndarray) -> ScanLines:
    """One line per group: summed statistics, TLS refit, extent of the members' support."""
    _, inverse = np.unique(groups, return_inverse=True)
    g = int(inverse.max()) + 1 if len(inverse) else 0
    counts = np.bincount(inverse, weights=lines.counts, minlength=g).astype(np.int64)
    moments = np.stack([np.bincount(inverse, weights=lines.moments[:, k], minlength=g)
                        for k in range(5)], axis=1)
    centre, direction = _tls_from_moments(counts, moments)
    tf = np.einsum("ij,ij->i", lines.first - centre[inverse], direction[inverse])
    tl = np.einsum("ij,ij->i", lines.last - centre[inverse], direction[inverse])
    t_lo = np.full(g, np.inf)
    t_hi = np.full(g, -np.inf)
    np.minimum.at(t_lo, inverse, np.minimum(tf, tl))
    np.maximum.at(t_hi, inverse, np.maximum(tf, tl))
    starts = centre + t_lo[:, None] * direction
    ends = centre + t_hi[:, None] * direction
    # First and last support points of the group: the members' extreme raw points.
    first = np.empty((g, 2))
    last = np.empty((g, 2))
    lo_member = np.where(tf <= tl, 0, 1)
    t_member_lo = np.minimum(tf, tl)
    t_member_hi = np.maximum(tf, tl)
    order_lo = np.lexsort((t_member_lo, inverse))
    take_lo = order_lo[np.r_[0, np.flatnonzero(np.diff(inverse[order_lo])) + 1]]
    order_hi = np.lexsort((-t_member_hi, inverse))
    take_hi = order_hi[np.r_[0, np.flatnonzero(np.diff(inverse[order_hi])) + 1]]
    raw = np.stack([lines.first, lines.last], axis=1)
    first[inverse[take_lo]] = raw[take_lo, lo_member[take_lo]]
    last[inverse[take_hi]] = raw[take_hi, 1 - lo_member[take_hi]]
    scans = np.zeros(g, np.int64)  # not meaningful for a group; distinct scans counted apart
    return ScanLines(starts, ends, scans, counts, moments, first, last)


def fuse_groups(lines: ScanLines,
                params: FusionParams | None = None) -> tuple[ScanLines, np.ndarray]:
    """Fused lines and, for every input line, the index of the fused line it went into."""
    p = params or FusionParams()
    current = lines
    assignment = np.arange(len(lines))
    for _ in range(max(p.passes, 1)):
        if len(current) == 0:
            break
        keys, members = _grid_entries(current.starts, current.ends, p)
        roots = _union_groups(keys, members, current.starts, current.ends, current.lengths,
                              float(np.cos(p.angle_tolerance)), float(p.offset_tolerance),
                              float(p.gap_tolerance), float(p.overlap_offset_tolerance),
                              float(p.overlap_fraction), len(current))
        _, inverse = np.unique(roots, return_inverse=True)
        assignment = inverse[assignment]
        current = _group(current, inverse)
    return current, assignment


def fuse_lines(lines: ScanLines, params: FusionParams | None = None, *,
               source: str = "") -> SegmentMap:
    """The segment map of fused lines, with ``support`` (points) and ``scan_support`` (scans).

    Segments are ordered by decreasing support; every segment is in ``NO_HALLWAY`` until
    :mod:`romap.hallways.trajectory` assigns hallways.
    """
    p = params or FusionParams()
    fused, assignment = fuse_groups(lines, p)
    g = len(fused)
    if g:
        pairs = np.unique(assignment * (int(lines.scans.max()) + 1) + lines.scans)
        n_scans = np.bincount(pairs // (int(lines.scans.max()) + 1), minlength=g)
    else:
        n_scans = np.zeros(0, np.int64)
    keep = ((n_scans >= p.min_scans) & (fused.counts >= p.min_points)
            & (fused.lengths >= p.min_length))
    idx = np.flatnonzero(keep)
    idx = idx[np.argsort(-fused.counts[idx], kind="stable")]
    seg_map = SegmentMap.from_arrays(
        fused.starts[idx], fused.ends[idx], ids=[f"s{k}" for k in range(len(idx))],
        hallways=np.full(len(idx), NO_HALLWAY), source=source,
    )
    seg_map.support = fused.counts[idx].copy()
    seg_map.scan_support = n_scans[idx].astype(np.int64)
    return seg_map
