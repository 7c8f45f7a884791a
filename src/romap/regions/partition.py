"""Every free cell of the grid in one region: hallway boxes first, then rooms cut at doors.

Free cells between a hallway's walls (and those up to ``corridor_cell_margin`` beyond them
reached from inside), in the largest piece of them connected inside the box, belong to that
hallway; where boxes overlap at a junction, to the hallway
whose centre line is nearest relative to its half-width. The remaining free cells are split at
openings narrower than ``door_width``: cells farther than half a door width from anything not
free are *cores*, each connected core (at least ``min_core_area``) seeds a room, and rooms grow
back over the free cells next to the walls, each cell to the seed it is reached from first (a
geodesic growth, so it never crosses a wall). Free pieces no seed reaches are rooms of their
own when at least ``min_room_area``; smaller ones join the neighbouring region they share the
most boundary with (4-neighbour contacts), so the pocket behind an open door leaf joins the room
it opens into, not the hallway behind the wall it is nearest to. Pieces touching no region (cut
off by walls) take the region of the nearest cell.
"""

from __future__ import annotations

import math

import numpy as np
from scipy import ndimage

from romap.grids.occupancy import OccupancyGrid
from romap.hallways.detect import Hallway
from romap.regions.params import RegionParams

#: Cell value of a cell in no region.
NO_CELL_REGION = -1
_CROSS = ndimage.generate_binary_structure(2, 1)


def hallway_cells(free: OccupancyGrid, hallways: list[Hallway], margin: float) -> np.ndarray:
    """(H, W) hallway index of each free cell of a hallway, else ``NO_CELL_REGION``.

    A hallway's cells are the free cells between its walls, plus those up to ``margin`` beyond
    them that are reached from inside without crossing a non-free cell (door recesses, not the
    room behind a thin wall).
    """
    h, w = free.shape
    out = np.full((h, w), NO_CELL_REGION, dtype=np.int64)
    if not hallways:
        return out
    rows, cols = np.nonzero(free.free)
    centres = free.centre_of(np.stack([rows, cols], axis=1))
    best = np.full(len(rows), np.inf)
    owner = np.full(len(rows), NO_CELL_REGION, dtype=np.int64)
    steps = math.ceil(margin / free.resolution) + 1
    for k, hallway in enumerate(hallways):
        uv = hallway.frame.to_frame(centres)
        half = 0.5 * hallway.frame.width
        along = (uv[:, 0] >= hallway.extent[0]) & (uv[:, 0] <= hallway.extent[1])
        outer = along & (np.abs(uv[:, 1]) <= half + margin)
        if not outer.any():
            continue
        inner = outer & (np.abs(uv[:, 1]) <= half)
        r, c = rows[outer], cols[outer]
        r0, c0 = r.min(), c.min()
        box = np.zeros((r.max() - r0 + 1, c.max() - c0 + 1), dtype=bool)
        seed = np.zeros_like(box)
        box[r - r0, c - c0] = True
        seed[rows[inner] - r0, cols[inner] - c0] = True
        reached = _main_piece(
            ndimage.binary_dilation(seed, structure=_CROSS, iterations=steps, mask=box))
        inside = np.zeros(len(rows), dtype=bool)
        inside[np.flatnonzero(outer)] = reached[r - r0, c - c0]
        depth = np.abs(uv[:, 1]) / half
        better = inside & (depth < best)
        owner[better] = k
        best[better] = depth[better]
    out[rows, cols] = owner
    return out


def _main_piece(mask: np.ndarray) -> np.ndarray:
    """The largest 4-connected piece of ``mask``: a hallway box that reaches through an opening
    (a hall beyond the corridor's end, a room behind a closed door line) keeps only the
    corridor's own free space."""
    pieces, n = ndimage.label(mask, structure=_CROSS)
    if n <= 1:
        return mask
    sizes = np.bincount(pieces.ravel())[1:]
    return pieces == int(np.argmax(sizes)) + 1


def grow(labels: np.ndarray, mask: np.ndarray, steps: int) -> np.ndarray:
    """Labels (>= 0) spread into unlabelled cells of ``mask`` one 4-neighbour step at a time,
    ``steps`` times or until nothing changes; a cell reached by several takes the largest."""
    out = labels.copy()
    for _ in range(steps):
        spread = np.full_like(out, NO_CELL_REGION)
        np.maximum(spread[1:], out[:-1], out=spread[1:])
        np.maximum(spread[:-1], out[1:], out=spread[:-1])
        np.maximum(spread[:, 1:], out[:, :-1], out=spread[:, 1:])
        np.maximum(spread[:, :-1], out[:, 1:], out=spread[:, :-1])
        todo = mask & (out == NO_CELL_REGION) & (spread != NO_CELL_REGION)
        if not todo.any():
            break
        out[todo] = spread[todo]
    return out


def fill_nearest(labels: np.ndarray, mask: np.ndarray) -> np.ndarray:
    """Unlabelled cells of ``mask`` take the label of the nearest labelled cell."""
    labelled = labels != NO_CELL_REGION
    todo = mask & ~labelled
    if not todo.any() or not labelled.any():
        return labels
    _, (ri, ci) = ndimage.distance_transform_edt(~labelled, return_indices=True)
    out = labels.copy()
    out[todo] = labels[ri[todo], ci[todo]]
    return out


def join_by_boundary(cells: np.ndarray, pieces: np.ndarray, n_pieces: int) -> np.ndarray:
    """Each piece (``pieces`` 1..n, 0 for none) takes the region (>= 0 in ``cells``) it has the
    most 4-neighbour contacts with; pieces touching no region keep their cells unlabelled."""
    keys = []
    for a, b in ((slice(1, None), slice(None, -1)), (slice(None, -1), slice(1, None))):
        for axis in (0, 1):
            sa = (a, slice(None)) if axis == 0 else (slice(None), a)
            sb = (b, slice(None)) if axis == 0 else (slice(None), b)
            piece, region = pieces[sa], cells[sb]
            touch = (piece > 0) & (region != NO_CELL_REGION)
            keys.append(np.stack([piece[touch], region[touch]], axis=1))
    pairs = np.concatenate(keys)
    if not len(pairs):
        return cells
    combos, counts = np.unique(pairs, axis=0, return_counts=True)
    # per piece the region with most contacts (ties: the smaller region id, for determinism)
    order = np.lexsort((combos[:, 1], -counts, combos[:, 0]))
    combos = combos[order]
    first = np.concatenate([[True], combos[1:, 0] != combos[:-1, 0]])
    target = np.full(n_pieces + 1, NO_CELL_REGION, dtype=np.int64)
    target[combos[first, 0]] = combos[first, 1]
    joined = target[pieces]
    return np.where((pieces > 0) & (joined != NO_CELL_REGION), joined, cells)


def partition_cells(free: OccupancyGrid, hallways: list[Hallway],
                    p: RegionParams) -> np.ndarray:
    """(H, W) region index of every free cell: hallways 0..H-1, then rooms (module docstring).

    Non-free cells hold ``NO_CELL_REGION``.
    """
    res = free.resolution
    mask = free.free
    cells = hallway_cells(free, hallways, p.corridor_cell_margin)
    rest = mask & (cells == NO_CELL_REGION)
    clearance = ndimage.distance_transform_edt(mask) * res
    cores, n_cores = ndimage.label(rest & (clearance > 0.5 * p.door_width), structure=_CROSS)
    next_id = len(hallways)
    if n_cores:
        area = ndimage.sum_labels(np.ones_like(cores), cores, np.arange(1, n_cores + 1)) * res**2
        keep = np.flatnonzero(area >= p.min_core_area) + 1
        remap = np.full(n_cores + 1, NO_CELL_REGION, dtype=np.int64)
        remap[keep] = next_id + np.arange(len(keep))
        seeds = remap[cores]
        next_id += len(keep)
        seeds[cells != NO_CELL_REGION] = cells[cells != NO_CELL_REGION]
        steps = math.ceil(0.5 * p.door_width / res) + 2
        room_only = np.where(seeds >= len(hallways), seeds, NO_CELL_REGION)
        grown = grow(room_only, rest, steps)
        cells = np.where(grown != NO_CELL_REGION, grown, cells)
    left = mask & (cells == NO_CELL_REGION)
    pieces, n_pieces = ndimage.label(left, structure=_CROSS)
    if n_pieces:
        area = ndimage.sum_labels(np.ones_like(pieces), pieces,
                                  np.arange(1, n_pieces + 1)) * res**2
        big = np.flatnonzero(area >= p.min_room_area) + 1
        remap = np.full(n_pieces + 1, NO_CELL_REGION, dtype=np.int64)
        remap[big] = next_id + np.arange(len(big))
        own = remap[pieces]
        cells = np.where(own != NO_CELL_REGION, own, cells)
        pieces[own != NO_CELL_REGION] = 0
        cells = join_by_boundary(cells, pieces, n_pieces)
    return fill_nearest(cells, mask)
