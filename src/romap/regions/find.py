"""``find_regions``: one region finder for logs (free space ray-cast from the scans, plus the
robot's path) and occupancy grids (free space only).

Steps: hallways from corridor candidates checked against the walls
(:mod:`~romap.regions.corridors`); segments into hallways by their boxes; free cells into
hallways and rooms (:mod:`~romap.regions.partition`); the other segments into the region nearest
to them (:mod:`~romap.regions.segments`); kinds, outlines, wall lines and wall groups; doorways
between regions (:mod:`~romap.regions.doorways`). Region ids: hallways first (region id =
hallway index), then rooms and halls.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np
from scipy import ndimage

from romap.grids.occupancy import OccupancyGrid
from romap.hallways.detect import Hallway, assign_hallways
from romap.hallways.frames import sides_in_frame
from romap.hallways.trajectory import StraightRun
from romap.regions.corridors import find_hallways, hallway_box
from romap.regions.doorways import Doorway, find_doorways
from romap.regions.outline import mask_outline, polygon_area
from romap.regions.params import RegionParams
from romap.regions.partition import partition_cells
from romap.regions.segments import room_wall_lines, segment_regions
from romap.segment_map import (
    LEFT,
    NO_HALLWAY,
    NO_REGION,
    NO_SIDE,
    NO_WALL_GROUP,
    RIGHT,
    Region,
    SegmentMap,
)


@dataclass
class RegionResult:
    """What :func:`find_regions` found.

    Attributes:
        seg_map: the map with ``hallways``, ``sides``, ``frames`` (hallways only), ``regions``,
            ``region_table`` and ``wall_groups`` set.
        cells: (H, W) region id of every cell of the grid (``NO_REGION`` for non-free cells).
        doorways: openings between regions.
        unassigned: number of segments in no region (too far from any free cell).
        notes: one-line remarks for the user (no path, degenerate regions, ...).
    """

    seg_map: SegmentMap
    cells: np.ndarray
    doorways: list[Doorway] = field(default_factory=list)
    unassigned: int = 0
    notes: list[str] = field(default_factory=list)

    @property
    def regions(self) -> dict[int, Region]:
        """Region id -> :class:`Region` (the map's region table)."""
        return self.seg_map.region_table


def find_regions(free: OccupancyGrid, seg_map: SegmentMap, path: np.ndarray | None = None,
                 params: RegionParams | None = None, *,
                 runs: list[StraightRun] | None = None) -> RegionResult:
    """Every segment of ``seg_map`` and every free cell of ``free`` in one region.

    ``path`` is the robot's (K, 2) positions when known (logs); without it, hallways come from
    the straight free bands of the grid alone. ``runs`` are further corridor candidates found by
    the caller (a grid's medial axis), weighed like the path's. The map's own hallways are
    replaced.
    """
    p = params or RegionParams()
    notes = []
    if path is None or len(path) < 2:
        notes.append("no robot path: hallways from the free space of the grid only")
    elif _travel(path) < p.trajectory.min_run_length:
        notes.append(f"the robot moved {_travel(path):.1f} m, less than one straight run of "
                     f"{p.trajectory.min_run_length:g} m: hallways from the free space only")
    hallways = find_hallways(seg_map, free, path, p, runs)
    assigned = assign_hallways(seg_map, hallways, p.hallways)
    # assign_hallways drops hallways that hold no segment: keep the ones it kept, in its order
    kept = [hallways[k] for k in _kept_order(seg_map, hallways, assigned, p)]
    cells = partition_cells(free, kept, p)
    regions = segment_regions(assigned, free, cells, len(kept), p)
    out = _with_hallway_members(assigned, kept, regions)
    table, groups, degenerate = _region_table(out, free, cells, hallways=kept,
                                              regions=regions, p=p)
    if degenerate:
        notes.append(f"{degenerate} region(s) with no free area: outline from their segments")
    out = replace(out, regions=regions, region_table=table, wall_groups=groups)
    unassigned = int(np.sum(regions == NO_REGION))
    if unassigned:
        notes.append(f"{unassigned} of {len(seg_map)} segment(s) lie in no region "
                     f"(farther than {p.segment_reach:g} m from any free cell)")
    return RegionResult(out, cells, find_doorways(free, cells), unassigned, notes)


def _travel(path: np.ndarray) -> float:
    """Length (m) of the finite part of a path."""
    xy = np.asarray(path, dtype=float).reshape(-1, 2)
    xy = xy[np.all(np.isfinite(xy), axis=1)]
    return float(np.hypot(*np.diff(xy, axis=0).T).sum()) if len(xy) > 1 else 0.0


def _kept_order(seg_map: SegmentMap, hallways: list[Hallway], assigned: SegmentMap,
                p: RegionParams) -> list[int]:
    """Indices into ``hallways`` of the hallways ``assign_hallways`` kept, in its numbering."""
    kept = []
    for h in assigned.hallway_ids:
        frame = assigned.frames[h]
        kept.append(next(k for k, hw in enumerate(hallways) if hw.frame is frame))
    return kept


def _with_hallway_members(seg_map: SegmentMap, hallways: list[Hallway],
                          regions: np.ndarray) -> SegmentMap:
    """Hallway index and side follow the segments' regions: segments outside every box whose
    nearest cells are a hallway's join it, box segments that went to a room leave it."""
    in_hallway = (regions >= 0) & (regions < len(hallways))
    hall = np.where(in_hallway, regions, NO_HALLWAY)
    sides = np.where(hall == seg_map.hallways, seg_map.sides, NO_SIDE).astype(np.int8)
    join = np.flatnonzero(in_hallway & (seg_map.hallways != hall))
    for h in np.unique(regions[join]):
        idx = join[regions[join] == h]
        sides[idx] = sides_in_frame(hallways[h].frame, seg_map.starts[idx], seg_map.ends[idx])
    return replace(seg_map, hallways=hall, sides=sides)


def _hallway_lines(hallway: Hallway) -> tuple:
    box = hallway_box(hallway, 0.0)
    # box corners: (u0,-h) (u1,-h) (u1,h) (u0,h): the left wall first, then the right
    left = (tuple(map(float, box[3])), tuple(map(float, box[2])))
    right = (tuple(map(float, box[0])), tuple(map(float, box[1])))
    return (left, right)


def _region_table(seg_map: SegmentMap, free: OccupancyGrid, cells: np.ndarray, *,
                  hallways: list[Hallway], regions: np.ndarray,
                  p: RegionParams) -> tuple[dict[int, Region], np.ndarray, int]:
    """Region table, wall group per segment, and the number of regions with no free area."""
    groups = np.full(len(seg_map), NO_WALL_GROUP, dtype=np.int64)
    table: dict[int, Region] = {}
    n_cells = int(cells.max()) + 1 if cells.size and cells.max() >= 0 else 0
    n_regions = max(n_cells, len(hallways), int(regions.max()) + 1 if len(regions) else 0)
    degenerate = 0
    boxes = ndimage.find_objects(cells + 1) if cells.size else []
    for rid in range(n_regions):
        idx = np.flatnonzero(regions == rid)
        box = boxes[rid] if rid < len(boxes) else None
        outline = (np.zeros((0, 2)) if box is None
                   else mask_outline(free, cells[box] == rid, (box[0].start, box[1].start)))
        if rid < len(hallways):
            hallway = hallways[rid]
            if len(outline) < 3:
                outline = hallway_box(hallway, 0.0)
            sides = seg_map.sides[idx]
            groups[idx[sides == LEFT]] = 0
            groups[idx[sides == RIGHT]] = 1
            table[rid] = Region(rid, "hallway", outline, _hallway_lines(hallway), rid)
            continue
        if len(outline) < 3 and len(idx) == 0:
            continue
        if len(outline) < 3:
            degenerate += 1
            outline = _segment_hull(seg_map, idx)
        lines, g = room_wall_lines(seg_map, idx, p)
        groups[idx] = g
        area = abs(polygon_area(outline)) if len(outline) >= 3 else 0.0
        kind = "hall" if area >= p.hall_area else "room"
        table[rid] = Region(rid, kind, outline, tuple(lines), NO_HALLWAY)
    return table, groups, degenerate


def _segment_hull(seg_map: SegmentMap, idx: np.ndarray) -> np.ndarray:
    """Axis-aligned box around segments ``idx`` (a region the grid gives no free cell)."""
    pts = np.concatenate([seg_map.starts[idx], seg_map.ends[idx]])
    (x0, y0), (x1, y1) = pts.min(axis=0), pts.max(axis=0)
    return np.array([[x0, y0], [x1, y0], [x1, y1], [x0, y1]], dtype=float)
