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

from romap import numba_cache
from romap.scans.extract import ScanLines
from romap.segment_map import NO_HALLWAY, SegmentMap

numba_cache.configure()  # before any cache=True kernel is defined


@dataclass(frozen=True)
class FusionParams:
    """Parameters of fusion across scans (metres, radians, counts).

    Attributes:
        angle_tolerance: largest angle between compatible lines (rad). Default 5 degrees.
        offset_tolerance: largest distance of the shorter line's end points from the longer
            line (m). Default 0.04: door recesses are 0.05-0.15 m deep.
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
        end_support: each end of a fused segment is the farthest point reached by at least
            this many of its scan lines (in the first pass, when it has that many), so that one
            misaligned scan cannot stretch a wall over the door beside it. Default 2.
        end_support_lines: ... applied to segments of at least this many scan lines; with
            fewer (a door seen by 3-4 scans of a log with one scan a metre) every line counts.
            Default 6.
        min_scans: fused segments seen in fewer scans are dropped (moving people, noise).
            Default 2.
        min_points: fused segments with fewer points are dropped. Default 10.
        min_length: fused segments shorter than this are dropped (m). Default 0.2.
    """

    angle_tolerance: float = float(np.deg2rad(5.0))
    offset_tolerance: float = 0.04
    gap_tolerance: float = 0.15
    overlap_offset_tolerance: float = 0.12
    overlap_fraction: float = 0.5
    cell_size: float = 1.0
    passes: int = 2
    end_support: int = 2
    end_support_lines: int = 6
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
def _union_groups(keys, members, t_lo, t_hi, starts, ends, lengths, cos_tol,  # noqa: PLR0917
                  offset_tol, gap_tol, overlap_offset_tol, overlap_fraction, reach, n,
                  cell_lo, n_y, n_bins):
    """Union-find over lines sharing a grid key.

    Entries are sorted by key, then by ``t_lo``, the start of their extent ``[t_lo, t_hi]``
    along the key's angle bin: a line cannot be compatible with entries starting more than
    ``reach`` past its own end, so the inner loop stops there (a sweep).

    A pair of lines shares every cell of the intersection of their cell ranges (``cell_lo``
    (n, 2): each line's first cell, see :func:`_grid_entries`); it is tested only in the first of
    them, its *canonical cell* (the intersection's lowest x and y). Within one angle bin the
    sweep sees the same pair in the same order in every cell (order and extents depend on the
    bin, not the cell), so this drops repeated visits only: the same pairs are tested, in the
    same orientation, and the groups (each the component of its smallest line index) are the
    same.
    """
    parent = np.arange(n)
    m = len(keys)
    a = 0
    while a < m:
        b = a
        while b < m and keys[b] == keys[a]:
            b += 1
        cell = keys[a] // n_bins
        kx = cell // n_y
        ky = cell - kx * n_y
        for p in range(a, b):
            i = members[p]
            ix, iy = cell_lo[i, 0], cell_lo[i, 1]
            for q in range(p + 1, b):
                if t_lo[q] > t_hi[p] + reach:
                    break
                j = members[q]
                if max(ix, cell_lo[j, 0]) != kx or max(iy, cell_lo[j, 1]) != ky:
                    continue  # tested in the canonical cell of the pair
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
    """(keys, line indices, t_lo, t_hi) of every grid cell / angle bin a line is entered in,
    sorted by key and t_lo (the line's extent along the bin's direction), then each line's first
    cell (n, 2), the number of cells along y and of angle bins (``key = (cx * n_y + cy) *
    n_bins + bin``)."""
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
    bins = np.concatenate([(own[line] + k) % n_bins for k in (-1, 0, 1)])
    members = np.concatenate([line, line, line])
    keys = np.tile(cell, 3) * n_bins + bins
    # Extent of each entry's line along its bin's direction, for the sweep.
    centre = (bins + 0.5) * bin_width
    c, s = np.cos(centre), np.sin(centre)
    t0 = starts[members, 0] * c + starts[members, 1] * s
    t1 = ends[members, 0] * c + ends[members, 1] * s
    t_lo, t_hi = np.minimum(t0, t1), np.maximum(t0, t1)
    order = np.lexsort((t_lo, keys))
    return keys[order], members[order], t_lo[order], t_hi[order], c0, n_y, n_bins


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


def _kth_extreme(values: np.ndarray, groups: np.ndarray, k: int,
                 min_members: int = 1) -> np.ndarray:
    """Per group, the member index holding the k-th smallest value in groups of at least
    ``min_members`` members, the smallest value in smaller groups."""
    order = np.lexsort((values, groups))
    starts = np.r_[0, np.flatnonzero(np.diff(groups[order])) + 1]
    sizes = np.diff(np.r_[starts, len(order)])
    rank = np.where(sizes >= max(min_members, k), k, 1)
    return order[starts + rank - 1]


def _group(lines: ScanLines, groups: np.ndarray, end_support: int = 1,
           end_support_lines: int = 1) -> ScanLines:
    """One line per group: summed statistics, TLS refit, extent of the members' support.

    Each end is the farthest reached by at least ``end_support`` members (in groups of at least
    ``end_support_lines`` members), so one misaligned scan cannot stretch a wall across the door
    beside it.
    """
    _, inverse = np.unique(groups, return_inverse=True)
    g = int(inverse.max()) + 1 if len(inverse) else 0
    counts = np.bincount(inverse, weights=lines.counts, minlength=g).astype(np.int64)
    moments = np.stack([np.bincount(inverse, weights=lines.moments[:, k], minlength=g)
                        for k in range(5)], axis=1)
    centre, direction = _tls_from_moments(counts, moments)
    tf = np.einsum("ij,ij->i", lines.first - centre[inverse], direction[inverse])
    tl = np.einsum("ij,ij->i", lines.last - centre[inverse], direction[inverse])
    lo_member = np.where(tf <= tl, 0, 1)
    t_member_lo = np.minimum(tf, tl)
    t_member_hi = np.maximum(tf, tl)
    k = max(int(end_support), 1)
    n_min = int(end_support_lines)
    take_lo = _kth_extreme(t_member_lo, inverse, k, n_min) if g else np.zeros(0, np.int64)
    take_hi = _kth_extreme(-t_member_hi, inverse, k, n_min) if g else np.zeros(0, np.int64)
    t_lo = np.empty(g)
    t_hi = np.empty(g)
    t_lo[inverse[take_lo]] = t_member_lo[take_lo]
    t_hi[inverse[take_hi]] = t_member_hi[take_hi]
    # A group whose k-th ends cross (short, scattered members) keeps its full extent.
    crossed = t_hi - t_lo <= 0
    if crossed.any():
        full_lo = np.full(g, np.inf)
        full_hi = np.full(g, -np.inf)
        np.minimum.at(full_lo, inverse, t_member_lo)
        np.maximum.at(full_hi, inverse, t_member_hi)
        t_lo[crossed] = full_lo[crossed]
        t_hi[crossed] = full_hi[crossed]
    starts = centre + t_lo[:, None] * direction
    ends = centre + t_hi[:, None] * direction
    # First and last support points: the raw points the ends were taken from.
    raw = np.stack([lines.first, lines.last], axis=1)
    first = centre + t_lo[:, None] * direction
    last = centre + t_hi[:, None] * direction
    keep = ~crossed[inverse[take_lo]]
    first[inverse[take_lo[keep]]] = raw[take_lo[keep], lo_member[take_lo[keep]]]
    keep = ~crossed[inverse[take_hi]]
    last[inverse[take_hi[keep]]] = raw[take_hi[keep], 1 - lo_member[take_hi[keep]]]
    scans = np.zeros(g, np.int64)  # not meaningful for a group; distinct scans counted apart
    return ScanLines(starts, ends, scans, counts, moments, first, last)


def fuse_groups(lines: ScanLines,
                params: FusionParams | None = None) -> tuple[ScanLines, np.ndarray]:
    """Fused lines and, for every input line, the index of the fused line it went into."""
    p = params or FusionParams()
    current = lines
    assignment = np.arange(len(lines))
    for n_pass in range(max(p.passes, 1)):
        if len(current) == 0:
            break
        keys, members, t_lo, t_hi, cell_lo, n_y, n_bins = _grid_entries(current.starts,
                                                                         current.ends, p)
        # Compatible lines come within this distance of each other somewhere.
        reach = float(np.hypot(p.gap_tolerance, max(p.offset_tolerance,
                                                    p.overlap_offset_tolerance))) + 1e-9
        roots = _union_groups(keys, members, t_lo, t_hi, current.starts, current.ends,
                              current.lengths, float(np.cos(p.angle_tolerance)),
                              float(p.offset_tolerance), float(p.gap_tolerance),
                              float(p.overlap_offset_tolerance), float(p.overlap_fraction),
                              reach, len(current), cell_lo, n_y, n_bins)
        _, inverse = np.unique(roots, return_inverse=True)
        assignment = inverse[assignment]
        first = n_pass == 0
        current = _group(current, inverse, p.end_support if first else 1,
                         p.end_support_lines if first else 1)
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
