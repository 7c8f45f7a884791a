"""Line segments along the faces of occupied cells that look onto free space.

1. **Boundary edges**: every side shared by an OCCUPIED and a FREE cell is a unit edge of the
   cell lattice, directed so that free space lies on its left (the wall's surface as a laser in
   the free space would see it).
2. **Chains**: edges are linked end to start into polylines (closed around obstacles, open where
   the wall runs on into unknown space). Where two occupied cells touch only at a corner the
   chain turns to keep them joined, so a diagonal wall of single cells is one chain.
3. **Straight pieces**: each chain is split by Douglas-Peucker with ``tolerance_cells``, and
   neighbouring pieces that still fit one line within ``merge_cells`` are joined again; every
   piece becomes one segment on the total-least-squares line through its edges' midpoints,
   ending where the piece's end vertices project onto it. So a wall gives one segment per straight
   run, and a door leaf set back in a recess, a jamb, or an open leaf standing off the wall give
   their own. Pieces shorter than ``min_length`` are dropped.

A thin object (an open door leaf, a board) faces free space on both sides and gives one segment
per face, as a laser that saw both faces would.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np

from romap.grids.occupancy import OccupancyGrid
from romap.hallways.trajectory import douglas_peucker, tls_line
from romap.segment_map import NO_HALLWAY, SegmentMap


@dataclass(frozen=True)
class GridSegmentParams:
    """Parameters of :func:`grid_segments`.

    Attributes:
        tolerance_cells: Douglas-Peucker splits a chain where a vertex lies farther than this
            many cells from its chord. Default 1.0: a door set back by two cells is split off.
        merge_cells: neighbouring pieces are joined again while every edge midpoint of the two
            lies within this many cells of their joint line. Default 1.0: the stair steps of a
            diagonal wall (midpoints within 0.5 cell of it) make one segment, a 2-cell recess
            does not merge with its jamb.
        min_length: shorter pieces are dropped (m). Default 0.1.
    """

    tolerance_cells: float = 1.0
    merge_cells: float = 1.0
    min_length: float = 0.1


def boundary_edges(free: np.ndarray, occupied: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Directed lattice edges between occupied and free cells, free on the left.

    Returns (E, 2) start and end vertices as integer (i, j) = (y, x) lattice coordinates: vertex
    (i, j) is the corner at x = j, y = i cells from the grid's origin.
    """
    h, w = free.shape
    pad_f = np.zeros((h + 2, w + 2), dtype=bool)
    pad_o = np.zeros((h + 2, w + 2), dtype=bool)
    pad_f[1:-1, 1:-1], pad_o[1:-1, 1:-1] = free, occupied
    starts, ends = [], []
    # (row offset, col offset) of the free neighbour, and the edge's start/end corner offsets
    # relative to the occupied cell's lower-left corner (i, j).
    cases = (((1, 0), (1, 0), (1, 1)),    # free above: walk +x along the top side
             ((-1, 0), (0, 1), (0, 0)),   # free below: walk -x along the bottom side
             ((0, 1), (1, 1), (0, 1)),    # free right: walk -y along the right side
             ((0, -1), (0, 0), (1, 0)))   # free left: walk +y along the left side
    for (dr, dc), a, b in cases:
        nb = pad_f[1 + dr:h + 1 + dr, 1 + dc:w + 1 + dc]
        r, c = np.nonzero(occupied & nb)
        starts.append(np.stack([r + a[0], c + a[1]], axis=1))
        ends.append(np.stack([r + b[0], c + b[1]], axis=1))
    return np.concatenate(starts), np.concatenate(ends)


def _successors(starts: np.ndarray, ends: np.ndarray, width: int) -> np.ndarray:
    """Index of the edge that continues each edge (-1 at a chain's end); at a vertex with two
    ways on (occupied cells touching at a corner) the left turn."""
    key_s = starts[:, 0] * (width + 2) + starts[:, 1]
    key_e = ends[:, 0] * (width + 2) + ends[:, 1]
    order = np.argsort(key_s, kind="stable")
    sorted_s = key_s[order]
    lo = np.searchsorted(sorted_s, key_e, side="left")
    hi = np.searchsorted(sorted_s, key_e, side="right")
    succ = np.full(len(starts), -1, dtype=np.int64)
    one = hi - lo == 1
    succ[one] = order[lo[one]]
    d = ends - starts
    for k in np.flatnonzero(hi - lo >= 2):
        options = order[lo[k]:hi[k]]
        cross = d[k, 1] * d[options, 0] - d[k, 0] * d[options, 1]  # (x, y) = (j, i)
        succ[k] = options[int(np.argmax(cross))]
    return succ


def chains(starts: np.ndarray, ends: np.ndarray, width: int) -> list[tuple[np.ndarray, bool]]:
    """Edge index sequences of the boundary chains, each with whether it is closed."""
    succ = _successors(starts, ends, width)
    has_pred = np.zeros(len(succ), dtype=bool)
    has_pred[succ[succ >= 0]] = True
    seen = np.zeros(len(succ), dtype=bool)
    out: list[tuple[np.ndarray, bool]] = []
    heads = list(np.flatnonzero(~has_pred)) + list(range(len(succ)))
    for head in heads:
        if seen[head]:
            continue
        path, k = [], int(head)
        while k >= 0 and not seen[k]:
            seen[k] = True
            path.append(k)
            k = int(succ[k])
        out.append((np.asarray(path, dtype=np.int64), k == head))
    return out


def _corners(vertices: np.ndarray, closed: bool, tolerance: float) -> np.ndarray:
    """Indices of a chain's vertices where straight pieces meet (Douglas-Peucker)."""
    if not closed:
        return douglas_peucker(vertices, tolerance)
    n = len(vertices)
    far = int(np.argmax(np.hypot(*(vertices - vertices[0]).T)))
    loop = np.concatenate([vertices, vertices[:1]])
    first = douglas_peucker(loop[:far + 1], tolerance)
    second = far + douglas_peucker(loop[far:], tolerance)
    keep = np.unique(np.concatenate([first, second])) % n
    keep = np.unique(keep)
    if len(keep) > 3:  # the seam at vertex 0 is a corner only if it bends the outline
        prev, nxt = vertices[keep[-1]], vertices[keep[1]]
        chord = nxt - prev
        rel = vertices[0] - prev
        off = abs(rel[0] * chord[1] - rel[1] * chord[0]) / max(np.hypot(*chord), 1e-12)
        if off <= tolerance:
            keep = keep[1:]
    return keep


def _max_offset(points: np.ndarray) -> float:
    """Largest distance of ``points`` from their total-least-squares line."""
    if len(points) < 3:
        return 0.0
    centre, axis = tls_line(points)
    rel = points - centre
    return float(np.max(np.abs(rel[:, 0] * axis[1] - rel[:, 1] * axis[0])))


def _merged(bounds: list[int], mids: np.ndarray, tolerance: float) -> list[tuple[int, int]]:
    """Pieces ``(a, b)`` (edges a..b-1) from consecutive ``bounds``, neighbours joined from the
    chain's start while the edge midpoints of the joined piece fit one line within
    ``tolerance``."""
    n = len(mids)
    pieces: list[tuple[int, int]] = []
    for a, b in itertools.pairwise(bounds):
        if pieces:
            a0 = pieces[-1][0]
            if _max_offset(mids[np.arange(a0, b) % n]) <= tolerance:
                pieces[-1] = (a0, b)
                continue
        pieces.append((a, b))
    return pieces


def _piece_segment(mid: np.ndarray, a: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The segment on the TLS line of edge midpoints ``mid`` from the projection of ``a`` to that
    of ``b``."""
    if len(mid) == 1:
        return a, b
    centre, axis = tls_line(mid)
    return (centre + ((a - centre) @ axis) * axis, centre + ((b - centre) @ axis) * axis)


def grid_segments(grid: OccupancyGrid, params: GridSegmentParams | None = None,
                  source: str = "") -> SegmentMap:
    """The segment map of a grid's walls and obstacles (see the module docstring), in metres,
    with no hallways yet (hallway index ``NO_HALLWAY``)."""
    p = params or GridSegmentParams()
    starts, ends = boundary_edges(grid.free, grid.occupied)
    seg_starts: list[np.ndarray] = []
    seg_ends: list[np.ndarray] = []
    if len(starts):
        xy_s = starts[:, ::-1].astype(float)  # lattice (i, j) -> cell units (x, y)
        xy_e = ends[:, ::-1].astype(float)
        mids = 0.5 * (xy_s + xy_e)
        for edges, closed in chains(starts, ends, grid.shape[1]):
            vertices = xy_s[edges] if closed else np.concatenate([xy_s[edges], xy_e[edges[-1:]]])
            corners = _corners(vertices, closed, p.tolerance_cells)
            bounds = list(corners) + ([corners[0] + len(vertices)] if closed else [])
            chain_mids = mids[edges]
            for a, b in _merged(bounds, chain_mids, p.merge_cells):
                idx = np.arange(a, b) % len(edges)
                s, e = _piece_segment(chain_mids[idx], vertices[a % len(vertices)],
                                      vertices[b % len(vertices)])
                seg_starts.append(s)
                seg_ends.append(e)
    origin = np.asarray(grid.origin)
    s_m = origin + np.asarray(seg_starts, dtype=float).reshape(-1, 2) * grid.resolution
    e_m = origin + np.asarray(seg_ends, dtype=float).reshape(-1, 2) * grid.resolution
    keep = np.hypot(*(e_m - s_m).T) >= p.min_length
    s_m, e_m = s_m[keep], e_m[keep]
    return SegmentMap.from_arrays(s_m, e_m, ids=[f"g{k}" for k in range(len(s_m))],
                                  hallways=np.full(len(s_m), NO_HALLWAY), source=source)
