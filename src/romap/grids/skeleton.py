"""Corridor candidates from the free space's medial axis: no robot path needed, any curvature.

A corridor is a long stretch of free space of nearly constant width. Its medial axis (the
skeleton of the free mask, :func:`skimage.morphology.skeletonize`) runs along its middle, and
the clearance there (the distance transform, :func:`scipy.ndimage.distance_transform_edt`) is
half its width all along. Rooms give short skeleton pieces; a row of rooms joined by doors
gives a skeleton whose clearance drops at every door.

:func:`corridor_runs`, rule fixed before it was measured (docs/grids.md):

1. skeleton cells with clearance below ``min_clearance`` (narrower than a door: the passage
   through a door) or above ``max_clearance`` are dropped; cells with three or more skeleton
   neighbours (junctions) split the rest into branches, after spurs shorter than ``spur``
   m are pruned (the stubs the skeleton sends towards every door, recess and corner);
2. each branch is ordered along its length; a cell is *steady* when its clearance lies within
   ``tolerance`` (relative) of the branch's median clearance; gaps of up to ``max_gap`` m of
   unsteady cells (a door recess, a box at the wall) are bridged;
3. the end cells of a steady stretch wider than ``widening`` times its median clearance are
   cut off (the axis runs on through an opening into a hall), and so is a length of its median
   clearance at each end (the axis bends towards the corners there; the region finder grows a
   hallway along both its walls as far as they go, so the corridor still ends at its walls);
   every stretch at least
   ``min_length`` m long and ``min_aspect`` times its width (twice the median clearance) long
   is a corridor candidate; its cells, cut into straight
   pieces like a robot's path (:func:`romap.hallways.trajectory.straight_pieces`), become
   the candidate runs the region finder checks against the walls.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
from scipy import ndimage
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import breadth_first_order, connected_components

from romap.errors import RomapError
from romap.grids.occupancy import OccupancyGrid
from romap.hallways.trajectory import StraightRun, TrajectoryParams, group_pieces, straight_pieces


@dataclass(frozen=True)
class SkeletonParams:
    """The medial-axis corridor rule (metres, ratios; see the module docstring).

    Attributes:
        min_clearance: skeleton cells nearer than this to a non-free cell are dropped (m).
            Default 0.55: half the region finder's 1.1 m door width.
        max_clearance: ... and farther than this (m). Default 4: half its widest hallway.
        tolerance: a cell is steady within this share of the branch's median clearance.
            Default 0.3.
        max_gap: unsteady stretches up to this long inside a steady one are bridged (m).
            Default 1.0 (a door recess).
        min_length: shortest corridor stretch (m). Default 5, the region finder's shortest run.
        min_aspect: ... and at least this many times its width. Default 3, as free bands.
        spur: skeleton branches with a free end shorter than this are pruned (m). Default 2:
            a stub from a corridor's middle into a door or recess is about its half width.
        widening: a stretch's end cells wider than this times its median clearance are cut
            off (where the corridor opens into a hall). Default 1.1.
        straightness: the corridor stretches are cut into straight pieces at this tolerance
            (m), half the robot path's 0.5 m: a medial axis has no driving wobble, and a
            curved corridor's straight pieces then leave less of it outside their boxes.
    """

    min_clearance: float = 0.55
    max_clearance: float = 4.0
    tolerance: float = 0.3
    max_gap: float = 1.0
    min_length: float = 5.0
    min_aspect: float = 3.0
    spur: float = 2.0
    straightness: float = 0.25
    widening: float = 1.1


_EIGHT = np.ones((3, 3), dtype=bool)


def skeleton_clearance(free: OccupancyGrid) -> tuple[np.ndarray, np.ndarray]:
    """(H, W) bool medial axis of the free cells and (H, W) clearance (m) of every cell."""
    try:
        from skimage.morphology import skeletonize  # noqa: PLC0415  (only grids need it)
    except ImportError:
        raise RomapError("finding corridors in an occupancy grid needs scikit-image: "
                         "pip install 'romap[grids]'") from None

    mask = free.free
    clearance = ndimage.distance_transform_edt(mask) * free.resolution
    return skeletonize(mask), clearance


#: The 8 neighbours in order around a cell (row, col offsets), for crossing numbers.
_RING = ((1, 0), (1, 1), (0, 1), (-1, 1), (-1, 0), (-1, -1), (0, -1), (1, -1))


def _crossings(mask: np.ndarray) -> np.ndarray:
    """Per cell of ``mask``, how many separate skeleton arms leave it: the number of
    off-to-on steps around its 8-neighbour ring (3 or more at a junction; a diagonal stair
    step, whose cells have 3 neighbours, counts 2)."""
    padded = np.pad(mask, 1)
    h, w = mask.shape
    ring = [padded[1 + dr:1 + dr + h, 1 + dc:1 + dc + w] for dr, dc in _RING]
    steps = sum((~ring[k - 1]) & ring[k] for k in range(8))
    return np.where(mask, steps, 0)


def _ring_at(padded: np.ndarray, rc: np.ndarray) -> list[np.ndarray]:
    """The 8 neighbours (in ring order) of cells ``rc`` of a padded mask."""
    return [padded[rc[:, 0] + dr, rc[:, 1] + dc] for dr, dc in _RING]


def prune_spurs(skeleton: np.ndarray, steps: int) -> np.ndarray:
    """The skeleton without branches of fewer than ``steps`` cells that end freely: end cells
    (one arm, :func:`_crossings`) are peeled ``steps`` times, then the surviving ends grow back
    along the original skeleton as far (so long branches keep their full length), up to the
    first fork (where a pruned spur left the branch). Works on the skeleton's cells only."""
    original = np.pad(skeleton, 1)
    out = original.copy()
    for _ in range(steps):
        rc = np.argwhere(out)
        ring = _ring_at(out, rc)
        ends = rc[sum((~ring[k - 1]) & ring[k] for k in range(8)) <= 1]
        if len(ends) == 0:
            break
        out[ends[:, 0], ends[:, 1]] = False
    for _ in range(steps):
        rc = np.argwhere(out)
        ring = _ring_at(out, rc)
        ends = rc[sum((~ring[k - 1]) & ring[k] for k in range(8)) == 1]
        left = original & ~out
        choices = _ring_at(left, ends)
        ends = ends[sum(choices) == 1]  # a fork (spur) stops the growth
        grown = (ends[None] + np.array(_RING)[:, None]).reshape(-1, 2)
        grown = grown[left[grown[:, 0], grown[:, 1]]]
        if len(grown) == 0:
            break
        out[grown[:, 0], grown[:, 1]] = True
    return out[1:-1, 1:-1]


def _branches(cells: np.ndarray) -> list[np.ndarray]:
    """Ordered (K, 2) row/col cells of every branch of a thin skeleton mask ``cells``."""
    rc = np.argwhere(cells)
    if len(rc) == 0:
        return []
    index = np.full(cells.shape, -1, dtype=np.int64)
    index[rc[:, 0], rc[:, 1]] = np.arange(len(rc))
    rows, cols = [], []
    h, w = cells.shape
    for dr, dc in ((0, 1), (1, -1), (1, 0), (1, 1)):
        r2, c2 = rc[:, 0] + dr, rc[:, 1] + dc
        ok = (r2 >= 0) & (r2 < h) & (c2 >= 0) & (c2 < w)
        other = np.full(len(rc), -1)
        other[ok] = index[r2[ok], c2[ok]]
        has = other >= 0
        rows.append(np.flatnonzero(has))
        cols.append(other[has])
    i, j = np.concatenate(rows), np.concatenate(cols)
    graph = coo_matrix((np.ones(len(i)), (i, j)), shape=(len(rc), len(rc))).tocsr()
    graph = graph + graph.T
    degree = np.diff(graph.indptr)
    n, labels = connected_components(graph, directed=False)
    out = []
    for k in range(n):
        members = np.flatnonzero(labels == k)
        ends = members[degree[members] <= 1]
        start = int(ends[0]) if len(ends) else int(members[0])
        order = breadth_first_order(graph, start, directed=False, return_predecessors=False)
        out.append(rc[order])
    return out


def _steady_stretches(clear: np.ndarray, step: float, p: SkeletonParams) -> list[slice]:
    """Slices of an ordered branch's cells whose clearance stays near the branch median."""
    median = float(np.median(clear))
    steady = np.abs(clear - median) <= p.tolerance * median
    gap = max(round(p.max_gap / step), 1)
    pad = np.zeros(gap + 1, dtype=bool)  # so that closing neither grows nor eats the ends
    padded = np.concatenate([pad, steady, pad])
    bridged = ndimage.binary_closing(padded, structure=np.ones(gap + 1, bool))[gap + 1:-gap - 1]
    labels, _ = ndimage.label(bridged)
    need = max(p.min_length, p.min_aspect * 2.0 * median)
    return [s[0] for s in ndimage.find_objects(labels)
            if s is not None and (s[0].stop - s[0].start) * step >= need]


def _trimmed(clear: np.ndarray, widening: float) -> slice:
    """The stretch without the end cells where it widens (clearance above ``widening`` times
    its median): the medial axis runs on through an opening into the room or hall beyond."""
    wide = clear > widening * float(np.median(clear))
    narrow = np.flatnonzero(~wide)
    return slice(int(narrow[0]), int(narrow[-1]) + 1) if len(narrow) else slice(0, 0)


def corridor_paths(free: OccupancyGrid, params: SkeletonParams | None = None) -> list[np.ndarray]:
    """(K, 2) centre lines (m) of the corridor stretches of the free space (module docstring)."""
    p = params or SkeletonParams()
    skeleton, clearance = skeleton_clearance(free)
    keep = skeleton & (clearance >= p.min_clearance) & (clearance <= p.max_clearance)
    keep = prune_spurs(keep, max(round(p.spur / free.resolution), 1))
    branches = keep & (_crossings(keep) <= 2)
    paths = []
    for cells in _branches(branches):
        clear = clearance[cells[:, 0], cells[:, 1]]
        step = free.resolution * float(np.mean(np.hypot(*np.diff(cells, axis=0).T))) \
            if len(cells) > 1 else free.resolution
        for s in _steady_stretches(clear, step, p):
            part = cells[s][_trimmed(clear[s], p.widening)]
            cut = round(float(np.median(clear[s])) / step)
            if len(part) > 2 * cut + 1:
                paths.append(free.centre_of(part[cut:len(part) - cut]))
    return paths


def corridor_runs(free: OccupancyGrid, trajectory: TrajectoryParams,
                  params: SkeletonParams | None = None) -> list[StraightRun]:
    """Corridor candidates of the free space: the straight pieces of its corridor stretches
    grouped into runs like a robot's path (see the module docstring)."""
    p = params or SkeletonParams()
    cut = replace(trajectory, straightness=p.straightness)
    pieces = []
    for path in corridor_paths(free, p):
        pieces += straight_pieces(path, cut)
    return group_pieces(pieces, trajectory)
