"""The pair test of fusion and the TLS line of summed point statistics (numba kernels)."""

from __future__ import annotations

import numba
import numpy as np

from romap import numba_cache

numba_cache.configure()  # before any cache=True kernel is defined


@numba.njit(cache=True)
def compatible_xy(ax0, ay0, ax1, ay1, bx0, by0, bx1, by1,  # noqa: PLR0917
                  cos_tol, offset_tol, gap_tol, overlap_offset_tol, overlap_fraction) -> bool:
    """Whether segments a and b are compatible (see :mod:`romap.scans.fusion`); symmetric."""
    li = np.hypot(ax1 - ax0, ay1 - ay0)
    lj = np.hypot(bx1 - bx0, by1 - by0)
    if li < lj:
        ax0, ay0, ax1, ay1, bx0, by0, bx1, by1 = bx0, by0, bx1, by1, ax0, ay0, ax1, ay1
        li, lj = lj, li
    if li <= 0.0:
        return False
    dx = (ax1 - ax0) / li
    dy = (ay1 - ay0) / li
    parallel = True
    if lj > 0.0:
        ex = (bx1 - bx0) / lj
        ey = (by1 - by0) / lj
        parallel = abs(dx * ex + dy * ey) >= cos_tol
        # A short line's angle is noisy: past the angle tolerance it may still join a line at
        # least three times and 1 m longer when its turn across its own length stays within
        # twice the offset tolerance (short lines among themselves could chain wall to door).
        if not parallel and (li < max(3.0 * lj, 1.0)
                             or abs(dx * ey - dy * ex) * lj > 2.0 * offset_tol):
            return False
    qx = bx0 - ax0
    qy = by0 - ay0
    rx = bx1 - ax0
    ry = by1 - ay0
    offset = max(abs(-qx * dy + qy * dx), abs(-rx * dy + ry * dx))
    ta = qx * dx + qy * dy
    tb = rx * dx + ry * dy
    lo = min(ta, tb)
    hi = max(ta, tb)
    if offset <= offset_tol:
        return max(lo - li, -hi) <= gap_tol
    # Side by side copies of one surface (scans slightly misaligned): overlapping, a bit apart.
    overlap = min(hi, li) - max(lo, 0.0)
    return (parallel and offset <= overlap_offset_tol
            and overlap >= overlap_fraction * max(lj, 1e-12))


@numba.njit(cache=True)
def tls_line(count, mom):
    """(centre x, centre y, direction x, direction y, rms residual) of summed statistics."""
    cx = mom[0] / count
    cy = mom[1] / count
    sxx = mom[2] / count - cx * cx
    sxy = mom[3] / count - cx * cy
    syy = mom[4] / count - cy * cy
    theta = 0.5 * np.arctan2(2.0 * sxy, sxx - syy)
    smallest = 0.5 * (sxx + syy - np.hypot(sxx - syy, 2.0 * sxy))
    return cx, cy, np.cos(theta), np.sin(theta), np.sqrt(max(smallest, 0.0))
