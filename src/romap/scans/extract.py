"""Line extraction from single laser scans by split-and-merge with total-least-squares refits.

Each scan is taken in beam order. Returns are grouped into *runs*: consecutive valid beams whose
points lie closer together than a range-dependent gap; a no-return beam ends a run. A full-circle
scan whose last and first runs touch is joined across the wrap-around. Each run is split
recursively at the point farthest from the chord between its ends (iterative end-point fit) until
every point is within ``split_distance`` of its chord; each piece is then refitted by total least
squares (TLS), and adjacent pieces that are collinear within ``merge_angle`` / ``merge_offset`` and
still fit as one line are merged. Lines with too few points (scaled with the beam spacing) or
too short are dropped, and so are lines running along the beams (``max_incidence``): range jumps
between a near and a far surface and grazing views, not surfaces.

The whole log is processed by one numba kernel (compiled once, cached on disk), which is what makes
thousands of scans per second possible. Lines are returned in the world frame with their TLS
sufficient statistics so that :mod:`romap.scans.fusion` can refit merged lines to all their points
without keeping the points.
"""

from __future__ import annotations

from dataclasses import dataclass

import numba
import numpy as np

from romap import numba_cache
from romap.scan_log import ScanLog

numba_cache.configure()  # before any cache=True kernel is defined


@dataclass(frozen=True)
class ExtractParams:
    """Parameters of per-scan line extraction (metres, radians, counts).

    Attributes:
        split_distance: a run is split while some point lies farther than this from the chord
            between the run's end points (m). Default 0.03.
        min_points: fewest points a line may have at a beam spacing of ``min_points_spacing``
            (count); scaled for other spacings (4 at 1 degree), never below min(4, min_points).
            Default 8: lines with fewer points are noisy and bridge walls and doors in fusion.
        min_points_spacing: the beam spacing ``min_points`` refers to (rad). Default 0.5 degree.
        min_length: shortest line kept (m). Default 0.1.
        gap_distance: consecutive points farther apart than ``gap_distance + gap_range_factor *
            range`` start a new run (m). Default 0.15.
        gap_range_factor: growth of that gap with range, metres per metre (dimensionless).
            Default 0.05, i.e. 0.65 m allowed at 10 m range.
        merge_angle: adjacent pieces whose TLS lines differ by less than this may merge (rad).
            Default 2 degrees.
        merge_offset: ... and whose end points lie within this of the other's line (m).
            Default 0.03.
        min_range: returns closer than this are ignored (m). Default 0.05.
        max_range: returns farther than this are ignored: far points at grazing incidence make
            poor lines (m). Default 15.
        max_incidence: lines seen at a larger angle between the beam to their centre and their
            normal are dropped: lines along the beams are range-jump (mixed pixel) or grazing
            artefacts (rad). Default 80 degrees.
    """

    split_distance: float = 0.03
    min_points: int = 8
    min_points_spacing: float = float(np.deg2rad(0.5))
    min_length: float = 0.1
    gap_distance: float = 0.15
    gap_range_factor: float = 0.05
    merge_angle: float = float(np.deg2rad(2.0))
    merge_offset: float = 0.03
    min_range: float = 0.05
    max_range: float = 15.0
    max_incidence: float = float(np.deg2rad(80.0))


@dataclass
class ScanLines:
    """M lines extracted from the scans of a log, in the world frame.

    Attributes:
        starts, ends: (M, 2) end points: the first and last point of the line's run projected on
            its TLS line (m).
        scans: (M,) index of the scan each line came from.
        counts: (M,) number of points supporting the line.
        moments: (M, 5) TLS sufficient statistics of the points: sum x, sum y, sum xx, sum xy,
            sum yy (m, m^2).
        first, last: (M, 2) the raw first and last point of the run (m): their projections on any
            nearby line give the extent of the support along it.
    """

    starts: np.ndarray
    ends: np.ndarray
    scans: np.ndarray
    counts: np.ndarray
    moments: np.ndarray
    first: np.ndarray
    last: np.ndarray

    def __len__(self) -> int:
        return len(self.starts)

    @property
    def lengths(self) -> np.ndarray:
        """(M,) line lengths (m)."""
        return np.hypot(*(self.ends - self.starts).T)

    def subset(self, index: np.ndarray) -> ScanLines:
        """The lines selected by a boolean mask or index array."""
        return ScanLines(self.starts[index], self.ends[index], self.scans[index],
                         self.counts[index], self.moments[index], self.first[index],
                         self.last[index])


# ----- numba kernels ----------------------------------------------------------------------


@numba.njit(cache=True)
def _tls(px: np.ndarray, py: np.ndarray, idx: np.ndarray, a: int, b: int) -> tuple:
    """TLS line of points idx[a..b]: centroid (cx, cy), unit direction (dx, dy)."""
    n = b - a + 1
    cx = 0.0
    cy = 0.0
    for k in range(a, b + 1):
        cx += px[idx[k]]
        cy += py[idx[k]]
    cx /= n
    cy /= n
    sxx = 0.0
    sxy = 0.0
    syy = 0.0
    for k in range(a, b + 1):
        ex = px[idx[k]] - cx
        ey = py[idx[k]] - cy
        sxx += ex * ex
        sxy += ex * ey
        syy += ey * ey
    theta = 0.5 * np.arctan2(2.0 * sxy, sxx - syy)
    dx = np.cos(theta)
    dy = np.sin(theta)
    # Orient along the run (first point to last point).
    if (px[idx[b]] - px[idx[a]]) * dx + (py[idx[b]] - py[idx[a]]) * dy < 0:
        dx = -dx
        dy = -dy
    return cx, cy, dx, dy


@numba.njit(cache=True)
def _max_residual(px, py, idx, a, b, cx, cy, dx, dy) -> float:  # noqa: PLR0917
    worst = 0.0
    for k in range(a, b + 1):
        d = abs(-(px[idx[k]] - cx) * dy + (py[idx[k]] - cy) * dx)
        worst = max(worst, d)
    return worst


@numba.njit(cache=True)
def _split(px, py, idx, a, b, split_distance, out_a, out_b, n_out) -> int:  # noqa: PLR0917
    """Iterative end-point fit of run idx[a..b]; appends pieces (a, b) in order."""
    stack_a = np.empty(b - a + 2, np.int64)
    stack_b = np.empty(b - a + 2, np.int64)
    top = 0
    stack_a[0] = a
    stack_b[0] = b
    while top >= 0:
        lo = stack_a[top]
        hi = stack_b[top]
        top -= 1
        x0 = px[idx[lo]]
        y0 = py[idx[lo]]
        ux = px[idx[hi]] - x0
        uy = py[idx[hi]] - y0
        norm = np.hypot(ux, uy)
        worst = -1.0
        at = lo
        if norm > 1e-12 and hi - lo >= 2:
            for k in range(lo + 1, hi):
                d = abs((px[idx[k]] - x0) * uy - (py[idx[k]] - y0) * ux) / norm
                if d > worst:
                    worst = d
                    at = k
        if worst > split_distance and hi - lo + 1 > 2:
            # Push the right half first so that pieces come out in beam order.
            top += 1
            stack_a[top] = at
            stack_b[top] = hi
            top += 1
            stack_a[top] = lo
            stack_b[top] = at
        else:
            out_a[n_out] = lo
            out_b[n_out] = hi
            n_out += 1
    return n_out


@numba.njit(cache=True)
def _extract_all(ranges, angles, offsets, poses, split_distance, min_points, min_length,  # noqa: PLR0917
                 gap_distance, gap_range_factor, merge_angle, merge_offset, min_range, max_range,
                 max_incidence, points_spacing):
    # Scans are ragged: scan s has the beams offsets[s]:offsets[s + 1] of ranges and angles.
    n_scans = len(offsets) - 1
    n_beams = 0
    for s in range(n_scans):
        n_beams = max(n_beams, offsets[s + 1] - offsets[s])
    cap = len(ranges) // 2 + n_scans
    starts = np.empty((cap, 2))
    ends = np.empty((cap, 2))
    scans = np.empty(cap, np.int64)
    counts = np.empty(cap, np.int64)
    moments = np.empty((cap, 5))
    first = np.empty((cap, 2))
    last = np.empty((cap, 2))
    m = 0
    px = np.empty(n_beams)
    py = np.empty(n_beams)
    rr = np.empty(n_beams)
    beam = np.empty(n_beams, np.int64)
    order = np.empty(n_beams, np.int64)
    tmp = np.empty(n_beams, np.int64)
    run_a = np.empty(n_beams + 1, np.int64)
    run_b = np.empty(n_beams + 1, np.int64)
    piece_a = np.empty(2 * n_beams + 2, np.int64)
    piece_b = np.empty(2 * n_beams + 2, np.int64)
    cos_merge = np.cos(merge_angle)
    sin_incidence = np.sin(max_incidence)
    for s in range(n_scans):
        x, y, th = poses[s, 0], poses[s, 1], poses[s, 2]
        # Valid returns in beam order; note the beam index to detect no-return holes.
        nv = 0
        amin = np.inf
        amax = -np.inf
        n_ang = 0
        lo = offsets[s]
        width = offsets[s + 1] - lo
        for j in range(width):
            a = angles[lo + j]
            if not np.isfinite(a):
                continue
            n_ang += 1
            amin = min(amin, a)
            amax = max(amax, a)
            r = ranges[lo + j]
            if not (np.isfinite(r) and min_range <= r <= max_range):
                continue
            px[nv] = x + r * np.cos(th + a)
            py[nv] = y + r * np.sin(th + a)
            rr[nv] = r
            beam[nv] = j
            nv += 1
        # Fewest points per line, scaled to this scan's beam spacing (see ExtractParams).
        step = (amax - amin) / max(n_ang - 1, 1)
        need = min_points
        if step > 0:
            need = max(min(min_points, 4), int(np.round(min_points * points_spacing / step)))
        if nv < need:
            continue
        # Runs: break at no-return beams and at gaps between consecutive points.
        n_runs = 0
        run_a[0] = 0
        for k in range(1, nv):
            gap = np.hypot(px[k] - px[k - 1], py[k] - py[k - 1])
            limit = gap_distance + gap_range_factor * max(rr[k], rr[k - 1])
            if beam[k] != beam[k - 1] + 1 or gap > limit:
                run_b[n_runs] = k - 1
                n_runs += 1
                run_a[n_runs] = k
        run_b[n_runs] = nv - 1
        n_runs += 1
        for k in range(nv):
            order[k] = k
        # Full circle: join the last run to the first when they are contiguous across the wrap.
        full_circle = amax - amin + 1.5 * step >= 2 * np.pi
        closed = False
        if full_circle and beam[0] == 0 and beam[nv - 1] == width - 1:
            gap = np.hypot(px[0] - px[nv - 1], py[0] - py[nv - 1])
            touching = gap <= gap_distance + gap_range_factor * max(rr[0], rr[nv - 1])
            closed = touching and n_runs == 1
            if touching and n_runs > 1:
                shift = run_a[n_runs - 1]
                tail = nv - shift
                for k in range(nv):
                    order[k] = (k + shift) % nv
                run_b[n_runs - 1] = run_b[0] + tail
                run_a[0] = 0
                # Runs 1..n-2 move right by `tail`; the joined run becomes run 0.
                for q in range(1, n_runs - 1):
                    run_a[q] += tail
                    run_b[q] += tail
                run_b[0] = run_b[n_runs - 1]
                n_runs -= 1
        for q in range(n_runs):
            a0 = run_a[q]
            b0 = run_b[q]
            if b0 - a0 + 1 < need:
                continue
            n_p = _split(px, py, order, a0, b0, split_distance, piece_a, piece_b, 0)
            if closed and n_p >= 2:
                # A closed loop: restart it at its first corner so no wall is cut at beam 0.
                shift = piece_b[0]
                for k in range(nv):
                    tmp[k] = order[(k + shift) % nv]
                for k in range(nv):
                    order[k] = tmp[k]
                # np.int64(0), not a literal 0: the same signature as the call above, so
                # numba compiles _split once
                n_p = _split(px, py, order, np.int64(0), nv - 1, split_distance, piece_a,
                             piece_b, 0)
            # Merge adjacent collinear pieces (greedy, left to right).
            w = 0
            for p in range(1, n_p):
                la, lb = piece_a[w], piece_b[w]
                ra, rb = piece_a[p], piece_b[p]
                merged = False
                if lb - la + 1 >= 2 and rb - ra + 1 >= 2:
                    c1x, c1y, d1x, d1y = _tls(px, py, order, la, lb)
                    c2x, c2y, d2x, d2y = _tls(px, py, order, ra, rb)
                    if abs(d1x * d2x + d1y * d2y) >= cos_merge:
                        off = abs(-(c2x - c1x) * d1y + (c2y - c1y) * d1x)
                        off2 = abs(-(c1x - c2x) * d2y + (c1y - c2y) * d2x)
                        if max(off, off2) <= merge_offset:
                            cx, cy, dx, dy = _tls(px, py, order, la, rb)
                            worst = _max_residual(px, py, order, la, rb, cx, cy, dx, dy)
                            merged = worst <= split_distance
                if merged:
                    piece_b[w] = rb
                else:
                    w += 1
                    piece_a[w] = ra
                    piece_b[w] = rb
            n_p = w + 1 if n_p > 0 else 0
            for p in range(n_p):
                a1, b1 = piece_a[p], piece_b[p]
                n = b1 - a1 + 1
                if n < need:
                    continue
                cx, cy, dx, dy = _tls(px, py, order, a1, b1)
                f = order[a1]
                g = order[b1]
                t0 = (px[f] - cx) * dx + (py[f] - cy) * dy
                t1 = (px[g] - cx) * dx + (py[g] - cy) * dy
                if t1 - t0 < min_length:
                    continue
                # Lines along the beams are range-jump or grazing artefacts, not surfaces.
                rx = cx - x
                ry = cy - y
                rn = np.hypot(rx, ry)
                if rn > 0 and abs(rx * dx + ry * dy) > sin_incidence * rn:
                    continue
                starts[m, 0] = cx + t0 * dx
                starts[m, 1] = cy + t0 * dy
                ends[m, 0] = cx + t1 * dx
                ends[m, 1] = cy + t1 * dy
                first[m, 0] = px[f]
                first[m, 1] = py[f]
                last[m, 0] = px[g]
                last[m, 1] = py[g]
                sx = 0.0
                sy = 0.0
                sxx = 0.0
                sxy = 0.0
                syy = 0.0
                for k in range(a1, b1 + 1):
                    qx = px[order[k]]
                    qy = py[order[k]]
                    sx += qx
                    sy += qy
                    sxx += qx * qx
                    sxy += qx * qy
                    syy += qy * qy
                moments[m, 0] = sx
                moments[m, 1] = sy
                moments[m, 2] = sxx
                moments[m, 3] = sxy
                moments[m, 4] = syy
                scans[m] = s
                counts[m] = n
                m += 1
    return (starts[:m].copy(), ends[:m].copy(), scans[:m].copy(), counts[:m].copy(),
            moments[:m].copy(), first[:m].copy(), last[:m].copy())


# ----- public API -------------------------------------------------------------------------


def extract_lines(log: ScanLog, params: ExtractParams | None = None) -> ScanLines:
    """Lines of every scan of ``log``, in the world frame (see module docstring)."""
    p = params or ExtractParams()
    ranges = np.ascontiguousarray(log.beam_ranges, dtype=np.float64)
    angles = np.ascontiguousarray(log.beam_angles, dtype=np.float64)
    offsets = np.ascontiguousarray(log.offsets, dtype=np.int64)
    poses = np.ascontiguousarray(log.laser_poses, dtype=np.float64)
    if ranges.size == 0:
        empty2 = np.zeros((0, 2))
        return ScanLines(empty2, empty2.copy(), np.zeros(0, np.int64), np.zeros(0, np.int64),
                         np.zeros((0, 5)), empty2.copy(), empty2.copy())
    out = _extract_all(ranges, angles, offsets, poses, float(p.split_distance),
                       int(max(p.min_points, 2)),
                       float(p.min_length), float(p.gap_distance), float(p.gap_range_factor),
                       float(p.merge_angle), float(p.merge_offset), float(p.min_range),
                       float(p.max_range), float(p.max_incidence),
                       float(p.min_points_spacing))
    return ScanLines(*out)


def extract_scan(ranges: np.ndarray, angles: np.ndarray,
                 pose: tuple[float, float, float] = (0.0, 0.0, 0.0),
                 params: ExtractParams | None = None) -> ScanLines:
    """Lines of one scan given its ranges and beam angles (rad) from a laser at ``pose``."""
    r = np.asarray(ranges, dtype=float).reshape(1, -1)
    a = np.asarray(angles, dtype=float).reshape(1, -1)
    pose_row = np.asarray(pose, dtype=float).reshape(1, 3)
    log = ScanLog.from_rows(times=np.zeros(1), laser_poses=pose_row, robot_poses=pose_row.copy(),
                            ranges=r, angles=a, max_ranges=np.full(1, np.inf))
    return extract_lines(log, params)
