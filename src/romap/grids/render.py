"""Occupancy grids drawn from simulator worlds, with the true regions rasterised beside them.

Walls are drawn ``wall_thickness`` thick about their lines, door leaves ``leaf_thickness``
thick, furniture and other clutter filled. Free space is what the robot could reach: the
non-occupied cells connected (4-neighbourhood) to its path; everything else is UNKNOWN, as in a
map a SLAM system saves. :func:`truth_labels` gives per free cell the index of the true region
whose interior polygon holds its centre (-1 for none), the reference of
:mod:`romap.evaluation.rooms`.
"""

from __future__ import annotations

import numpy as np
from matplotlib.path import Path as PolygonPath
from scipy import ndimage

from romap.grids.floorplan import FloorPlan
from romap.grids.occupancy import FREE, OCCUPIED, UNKNOWN, OccupancyGrid
from romap.sim.world import World, door_surfaces

#: Empty border around the drawn world (m).
MARGIN = 1.0


def _draw_thick(occupied: np.ndarray, grid: OccupancyGrid, a: np.ndarray, b: np.ndarray,
                thickness: float) -> None:
    """Mark the cells whose centres lie within ``thickness / 2`` of segment a-b (at least the
    cells the segment passes through)."""
    half = max(thickness / 2, grid.resolution * 0.5)
    lo = np.minimum(a, b) - half
    hi = np.maximum(a, b) + half
    (r0, c0), (r1, c1) = grid.cell_of(lo), grid.cell_of(hi)
    r0, c0 = max(r0, 0), max(c0, 0)
    r1, c1 = min(r1, grid.shape[0] - 1), min(c1, grid.shape[1] - 1)
    if r1 < r0 or c1 < c0:
        return
    rr, cc = np.mgrid[r0:r1 + 1, c0:c1 + 1]
    centres = grid.centre_of(np.stack([rr, cc], axis=-1))
    d = b - a
    t = np.clip(((centres - a) @ d) / max(float(d @ d), 1e-12), 0.0, 1.0)
    dist = np.hypot(*np.moveaxis(centres - (a + t[..., None] * d), -1, 0))
    occupied[rr, cc] |= dist <= half


def _fill_polygon(mask: np.ndarray, grid: OccupancyGrid, polygon: np.ndarray) -> None:
    """Mark the cells whose centres lie inside ``polygon``."""
    lo, hi = grid.cell_of(polygon.min(axis=0)), grid.cell_of(polygon.max(axis=0))
    r0, c0 = np.maximum(lo, 0)
    r1, c1 = np.minimum(hi, np.array(grid.shape) - 1)
    if r1 < r0 or c1 < c0:
        return
    rr, cc = np.mgrid[r0:r1 + 1, c0:c1 + 1]
    centres = grid.centre_of(np.stack([rr, cc], axis=-1)).reshape(-1, 2)
    inside = PolygonPath(polygon).contains_points(centres).reshape(rr.shape)
    mask[rr, cc] |= inside


def render_world(world: World, resolution: float = 0.05, wall_thickness: float = 0.15,
                 leaf_thickness: float = 0.05) -> OccupancyGrid:
    """The occupancy grid of a world at ``resolution`` m/cell (see the module docstring)."""
    pts = [w.points for w in world.walls] + [c.polygon for c in world.clutter]
    pts += [np.array([d.start, d.end]) for d in world.doors] + [world.trajectory[:, 1:3]]
    allp = np.concatenate([np.asarray(p, float).reshape(-1, 2) for p in pts])
    origin = np.floor((allp.min(axis=0) - MARGIN) / resolution) * resolution
    size = np.ceil((allp.max(axis=0) + MARGIN - origin) / resolution).astype(int)
    grid = OccupancyGrid(np.zeros((size[1], size[0]), np.int8), resolution, tuple(origin))
    occupied = np.zeros(grid.shape, dtype=bool)
    for wall in world.walls:
        p = np.asarray(wall.points, float)
        for k in range(len(p) - 1):
            _draw_thick(occupied, grid, p[k], p[k + 1], wall_thickness)
    for door in world.doors:
        for a, b, _, _ in door_surfaces(door):
            _draw_thick(occupied, grid, np.asarray(a), np.asarray(b), leaf_thickness)
    for item in world.clutter:
        poly = np.asarray(item.polygon, float)
        _fill_polygon(occupied, grid, poly)
        for k in range(len(poly)):
            _draw_thick(occupied, grid, poly[k], poly[(k + 1) % len(poly)], 0.0)
    labels, _ = ndimage.label(~occupied)
    seeds = grid.cell_of(world.trajectory[:, 1:3])
    seeds = seeds[grid.inside(seeds)]
    reached = np.unique(labels[seeds[:, 0], seeds[:, 1]])
    reached = reached[reached > 0]
    cells = np.full(grid.shape, UNKNOWN, dtype=np.int8)
    cells[np.isin(labels, reached)] = FREE
    cells[occupied] = OCCUPIED
    return OccupancyGrid(cells, resolution, grid.origin)


def render_floorplan(plan: FloorPlan, resolution: float = 0.05) -> OccupancyGrid:
    """The occupancy grid of a floor plan, walls at the plan's thickness."""
    return render_world(plan.world, resolution, wall_thickness=plan.wall_thickness)


def truth_labels(plan: FloorPlan, grid: OccupancyGrid) -> np.ndarray:
    """(H, W) int: per FREE cell the id of the true region holding it, -1 elsewhere."""
    out = np.full(grid.shape, -1, dtype=np.int64)
    for region in plan.regions:
        mask = np.zeros(grid.shape, dtype=bool)
        _fill_polygon(mask, grid, np.asarray(region.outline, float))
        out[mask & grid.free] = region.id
    return out


def add_noise(grid: OccupancyGrid, seed: int = 0, specks: float = 0.002,
              ragged: float = 0.02) -> OccupancyGrid:
    """A copy with SLAM-like noise: a share ``specks`` of free cells turned into one-cell
    occupied specks, and a share ``ragged`` of wall-face cells grown by one cell into free
    space (ragged wall faces)."""
    rng = np.random.default_rng(seed)
    cells = grid.cells.copy()
    free = cells == FREE
    face = free & ndimage.binary_dilation(cells == OCCUPIED)
    cells[face & (rng.random(grid.shape) < ragged)] = OCCUPIED
    cells[free & ~face & (rng.random(grid.shape) < specks)] = OCCUPIED
    return OccupancyGrid(cells, grid.resolution, grid.origin)
