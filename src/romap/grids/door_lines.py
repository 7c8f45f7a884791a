"""Door lines: the openings in a wall, found from the wall-face segments on both sides of them.

A wall with a door gap gives two collinear face segments that point the same way (free space on
their left) with a free gap between the end of one and the start of the next. The line across
that gap is the door's threshold; the wall's other face gives a second, anti-parallel line a
wall's thickness away, and only lines with such a partner count (two aligned walls either side
of a corridor give a gap across it with no partner: the corridor's walls are in the way of the
other faces). Region finding cuts rooms at openings narrower than its
``door_width`` (1.1 m) by clearance alone, which cannot tell a 1.8 m double door from the free
space of a room; closing each door line for the partition separates rooms at doors of any width
up to ``max_gap``, and the doorway between the two regions lies on the line.

The parameters are fixed from door sizes, not tuned on the test plans: the narrowest doorway
0.5 m, the widest double door or opening 2.5 m; faces of one wall within 0.15 m (three cells of a
0.05 m map) and 10 degrees of one line; walls at most 0.5 m thick.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from romap.grids.occupancy import OCCUPIED, OccupancyGrid
from romap.segment_map import SegmentMap

#: How far either side of a door line a wall crossing it still blocks (m).
CROSS_REACH = 0.3


@dataclass(frozen=True)
class DoorLineParams:
    """Which gaps between wall faces are door lines (metres, radians, fraction).

    Attributes:
        min_gap: narrower gaps are not doorways (ragged faces, specks). Default 0.5.
        max_gap: wider gaps are open space, not a door. Default 2.5 (wide double doors).
        max_offset: the start of the next face lies at most this far off the line of the
            first. Default 0.15.
        max_angle: the two faces are at most this far from parallel. Default 10 degrees.
        min_face: faces shorter than this take no part (jambs, leaf edges). Default 0.2.
        min_free: share of the gap that must be free (and no wall may cross it). Default 0.9.
        max_thickness: a door line counts only with a partner on the wall's other face at most
            this far away (the wall's thickness), running the other way. Default 0.5.
    """

    min_gap: float = 0.5
    max_gap: float = 2.5
    max_offset: float = 0.15
    max_angle: float = float(np.deg2rad(10.0))
    min_face: float = 0.2
    min_free: float = 0.9
    max_thickness: float = 0.5


def _free_at(grid: OccupancyGrid, pts: np.ndarray) -> np.ndarray:
    """Whether each point lies in a free cell (outside the grid: not free)."""
    rc = grid.cell_of(pts)
    ok = grid.inside(rc)
    free = np.zeros(len(rc), dtype=bool)
    free[ok] = grid.free[rc[ok, 0], rc[ok, 1]]
    return free


def _is_open(grid: OccupancyGrid, a: np.ndarray, b: np.ndarray, min_free: float) -> bool:
    """Whether the gap a-b is open: at least ``min_free`` of it is free (two cells in from each
    end, where a door leaf meets its hinge), and no wall crosses it anywhere: no point of it is
    blocked together with the points ``CROSS_REACH`` either side of it. (A door leaf touches the
    line at its hinge from one side only; a wall across blocks both sides.)"""
    length = float(np.hypot(*(b - a)))
    n = max(int(length / (0.25 * grid.resolution)), 2)
    t = np.linspace(0.0, 1.0, n + 1)
    pts = a + t[:, None] * (b - a)
    free = _free_at(grid, pts)
    end = 2.0 * grid.resolution
    inner = (t * length > end) & ((1.0 - t) * length > end)
    if not inner.any() or free[inner].mean() < min_free:
        return False
    normal = np.array([a[1] - b[1], b[0] - a[0]]) / length
    blocked = (~free & ~_free_at(grid, pts + CROSS_REACH * normal)
               & ~_free_at(grid, pts - CROSS_REACH * normal))
    return not blocked.any()


def door_lines(grid: OccupancyGrid, seg_map: SegmentMap,
               params: DoorLineParams | None = None) -> np.ndarray:
    """(L, 2, 2) door lines (from, to) in metres: per face, the gap to the nearest collinear
    face ahead of it, when it is a door (see the module docstring); each face used once, and
    only lines confirmed by the wall's other face (:func:`_with_partner`)."""
    p = params or DoorLineParams()
    keep = np.flatnonzero(seg_map.lengths >= p.min_face)
    if len(keep) < 2:
        return np.zeros((0, 2, 2))
    starts, ends = seg_map.starts[keep], seg_map.ends[keep]
    direction = seg_map.directions[keep]
    d = starts[None, :, :] - ends[:, None, :]          # [i, j]: from end of i to start of j
    along = np.einsum("ijk,ik->ij", d, direction)
    lateral = np.abs(d[..., 0] * direction[:, None, 1] - d[..., 1] * direction[:, None, 0])
    parallel = direction @ direction.T >= np.cos(p.max_angle)
    ok = parallel & (along >= p.min_gap) & (along <= p.max_gap) & (lateral <= p.max_offset)
    lines, used = [], set()
    for i in np.argsort(seg_map.lengths[keep])[::-1]:
        candidates = np.flatnonzero(ok[i])
        for j in candidates[np.argsort(along[i, candidates])]:
            if int(j) in used:
                continue
            if _is_open(grid, ends[i], starts[j], p.min_free):
                lines.append((ends[i], starts[j]))
                used.add(int(j))
            break  # only the nearest face ahead: a farther one is across another wall piece
    return _with_partner(np.array(lines, dtype=float).reshape(-1, 2, 2), p)


def _with_partner(lines: np.ndarray, p: DoorLineParams) -> np.ndarray:
    """The lines matched by a line on the wall's other face: anti-parallel, beside it at most
    ``max_thickness`` away, overlapping most of its length. A gap between faces of two
    different walls (two aligned room walls either side of a corridor) has no such partner."""
    if len(lines) < 2:
        return lines[:0]
    vec = lines[:, 1] - lines[:, 0]
    length = np.hypot(vec[:, 0], vec[:, 1])
    u = vec / length[:, None]
    mid = lines.mean(axis=1)
    d = mid[None, :, :] - mid[:, None, :]                # [k, l]: from midpoint k to l
    along = np.abs(np.einsum("klc,kc->kl", d, u))
    across = np.abs(d[..., 0] * u[:, None, 1] - d[..., 1] * u[:, None, 0])
    anti = u @ u.T <= -np.cos(p.max_angle)
    similar = np.abs(length[:, None] - length[None, :]) <= 0.25 * length[:, None] + p.max_offset
    partner = anti & similar & (along <= 0.25 * length[:, None]) & (across <= p.max_thickness)
    return lines[partner.any(axis=1)]


def close_lines(grid: OccupancyGrid, lines: np.ndarray) -> tuple[OccupancyGrid, np.ndarray]:
    """A copy of ``grid`` with the free cells along each line (extended by one cell at both
    ends, so it meets the jambs) made OCCUPIED, and the (H, W) mask of those cells. The closed
    cells are 8-connected along each line, so no 4-neighbour path crosses it."""
    closed = np.zeros(grid.shape, dtype=bool)
    for a, b in np.asarray(lines, dtype=float).reshape(-1, 2, 2):
        length = float(np.hypot(*(b - a)))
        if length == 0.0:
            continue
        u = (b - a) / length
        first, last = a - u * grid.resolution, b + u * grid.resolution
        n = int(np.ceil((length + 2 * grid.resolution) / (0.25 * grid.resolution))) + 1
        rc = grid.cell_of(first + np.linspace(0.0, 1.0, n)[:, None] * (last - first))
        rc = rc[grid.inside(rc)]
        closed[rc[:, 0], rc[:, 1]] = True
    closed &= grid.free
    cells = grid.cells.copy()
    cells[closed] = OCCUPIED
    return OccupancyGrid(cells, grid.resolution, grid.origin), closed


def reopen(cells: np.ndarray, closed: np.ndarray) -> np.ndarray:
    """Region ids for the cells a door line closed: each connected stretch of them joins the
    region it shares most boundary with, so the doorway lies on the line."""
    from scipy import ndimage  # noqa: PLC0415

    from romap.regions.partition import fill_nearest, join_by_boundary  # noqa: PLC0415

    if not closed.any():
        return cells
    pieces, n = ndimage.label(closed, structure=ndimage.generate_binary_structure(2, 1))
    joined = join_by_boundary(cells, pieces, n)
    return fill_nearest(joined, closed)
