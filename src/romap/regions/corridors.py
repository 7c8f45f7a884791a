"""Hallways among the regions: corridor candidates checked against the walls beside them.

Candidates are the straight runs of the robot's path (:mod:`romap.hallways.trajectory`) and,
for maps without a path or corridors the robot did not drive straight along, the straight free
bands of the grid (:mod:`romap.regions.bands`). Each candidate becomes a hallway only when walls
in the segment map bound it on both sides (:mod:`romap.hallways.detect`, widths up to
``RegionParams.hallways.max_width``) and it is at least ``min_aspect`` times as long as wide.
A corridor that bends or changes width gives one straight hallway per piece; duplicates of one
corridor are joined.
"""

from __future__ import annotations

import numpy as np

from romap.grids.occupancy import OccupancyGrid
from romap.hallways.detect import Hallway, _hallway_of_run, _merge_duplicates
from romap.hallways.trajectory import StraightRun, straight_runs
from romap.regions.bands import band_runs
from romap.regions.open_band import is_open_band
from romap.regions.params import RegionParams
from romap.segment_map import SegmentMap


def _checked(seg_map: SegmentMap, runs: list[StraightRun], p: RegionParams) -> list[Hallway]:
    """The runs whose walls make a hallway, duplicates joined."""
    found = []
    for run in runs:
        hallway = _hallway_of_run(seg_map, run, p.hallways)
        if hallway is not None and _long_enough(hallway, p):
            found.append(hallway)
    merged = _merge_duplicates(seg_map, found, p.hallways, p.trajectory)
    return [h for h in merged if _long_enough(h, p)]


def inside_share(hallway: Hallway, others: list[Hallway], step: float = 0.5) -> float:
    """Share of ``hallway``'s centre line lying inside some hallway of ``others``."""
    f = hallway.frame
    u = np.arange(hallway.extent[0], hallway.extent[1] + 1e-9, step)
    pts = np.asarray(f.origin) + u[:, None] * np.asarray(f.axis)
    inside = np.zeros(len(pts), dtype=bool)
    for other in others:
        uv = other.frame.to_frame(pts)
        inside |= ((uv[:, 0] >= other.extent[0]) & (uv[:, 0] <= other.extent[1])
                   & (np.abs(uv[:, 1]) <= 0.5 * other.frame.width))
    return float(inside.mean()) if len(inside) else 0.0


def find_hallways(seg_map: SegmentMap, free: OccupancyGrid, path: np.ndarray | None,
                  p: RegionParams, extra_runs: list[StraightRun] | None = None) -> list[Hallway]:
    """The hallways of the map, longest first (see the module docstring).

    The robot's path is the stronger evidence: hallways from the grid's free bands are added
    only where less than a third of their centre line runs inside a hallway of the path, and
    only when no walls cross them (:func:`~romap.regions.open_band.is_open_band`: a row of
    rooms joined by doors is no corridor). ``extra_runs`` (corridor candidates the caller found
    otherwise, e.g. along a grid's medial axis) count as the path's.
    """
    runs = [] if path is None or len(path) < 2 else straight_runs(path, p.trajectory)
    runs = runs + list(extra_runs or [])
    from_path = _checked(seg_map, runs, p)
    from_bands = [h for h in _checked(seg_map, band_runs(free, seg_map, p), p)
                  if inside_share(h, from_path) < 1.0 / 3.0 and is_open_band(h, free)]
    return sorted(from_path + from_bands, key=lambda h: h.extent[1] - h.extent[0],
                  reverse=True)


def _long_enough(hallway: Hallway, p: RegionParams) -> bool:
    length = hallway.extent[1] - hallway.extent[0]
    return length >= p.min_aspect * hallway.frame.width


def hallway_box(hallway: Hallway, margin: float) -> np.ndarray:
    """(4, 2) counter-clockwise corners of a hallway's box, walls pushed out by ``margin``."""
    f = hallway.frame
    axis, normal = np.asarray(f.axis), np.asarray(f.normal)
    half = 0.5 * f.width + margin
    u0, u1 = hallway.extent
    origin = np.asarray(f.origin)
    return np.array([origin + u * axis + v * normal
                     for u, v in ((u0, -half), (u1, -half), (u1, half), (u0, half))])
