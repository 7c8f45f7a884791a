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

Lines are grouped incrementally (:mod:`romap.scans.incremental`): in scan order, each line is
tested against the running fused line (the *representative*) of every group near it, not against
the group's members, and joins the compatible group with the most points; other compatible
groups merge into it only when the points stay on one line (``straight_tolerance``), so the
walls either side of a corridor bend stay two segments. Every group becomes one segment refitted
by total least squares to all the points of its members (from their summed sufficient
statistics), its end points the extent of the members' support projected on the fitted line.
The grouping is run twice (``passes``): the second pass, longest fused segments first, joins
fused segments that became compatible once refitted.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from romap.scans.bends import split_bends
from romap.scans.extract import ScanLines
from romap.scans.incremental import incremental_groups
from romap.segment_map import NO_HALLWAY, SegmentMap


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
        straight_tolerance: two groups a line is compatible with are merged only when their
            points together lie within this root mean square distance of one line, and a
            fused group farther from its line is split where it bends (m; see
            :mod:`romap.scans.bends`), so that the walls either side of a corridor bend stay
            apart. Default 0.04, the offset tolerance.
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
    straight_tolerance: float = 0.04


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


def _pass_order(lines: ScanLines, first: bool) -> np.ndarray:
    """The order lines are fused in: scan order in the first pass (ties broken by position, so
    the result does not depend on the order lines are given in), most points first in later
    passes (long fused walls first, the pieces they absorb after)."""
    coords = (lines.ends[:, 1], lines.ends[:, 0], lines.starts[:, 1], lines.starts[:, 0])
    return np.lexsort((*coords, lines.scans if first else -lines.counts))


def fuse_groups(lines: ScanLines,
                params: FusionParams | None = None) -> tuple[ScanLines, np.ndarray]:
    """Fused lines and, for every input line, the index of the fused line it went into."""
    p = params or FusionParams()
    current = lines
    assignment = np.arange(len(lines))
    tolerances = (float(np.cos(p.angle_tolerance)), float(p.offset_tolerance),
                  float(p.gap_tolerance), float(p.overlap_offset_tolerance),
                  float(p.overlap_fraction))
    for n_pass in range(max(p.passes, 1)):
        if len(current) == 0:
            break
        first = n_pass == 0
        order = _pass_order(current, first)
        ordered = current.subset(order)
        roots = np.empty(len(current), np.int64)
        roots[order] = order[incremental_groups(
            ordered.starts, ordered.ends, ordered.counts, ordered.moments, tolerances,
            angle_tolerance=p.angle_tolerance, straight_tolerance=p.straight_tolerance,
            cell_size=p.cell_size)]
        _, inverse = np.unique(roots, return_inverse=True)
        _, inverse = np.unique(split_bends(current.counts, current.moments, inverse,
                                           p.straight_tolerance), return_inverse=True)
        assignment = inverse[assignment]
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
