"""From an occupancy-grid map (map_server YAML, or a floor image and its resolution) to a
segment map with regions and doorways, and on to a labelled map with pictures.

``extract_grid_map`` runs: read (:mod:`romap.grids.read`) -> tidy (:mod:`romap.grids.clean`) ->
segments along the walls (:mod:`romap.grids.segments`) -> regions by
:func:`romap.regions.find_regions` on the free space without free-standing clutter
(:mod:`romap.grids.free_space`) at a working resolution of at most 0.1 m
(:mod:`romap.grids.coarse`), with every door opening closed by its door line
(:mod:`romap.grids.door_lines`) and no robot path -> the door lines' cells back to the regions
beside them, and the doorways between regions. ``map_grid`` adds labelling with the
RO-Map model and writes ``map.json``, ``regions.json``, ``overview.EXT`` (the grid with regions,
doorways and labelled segments) and ``hallway_H.EXT``.
"""

from __future__ import annotations

import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from romap.errors import InputError, RomapError
from romap.grids.clean import CleanParams, clean_grid
from romap.grids.coarse import WORKING_RESOLUTION, coarsen, coarsening_factor, refine_labels
from romap.grids.door_lines import DoorLineParams, close_lines, door_lines, reopen
from romap.grids.free_space import ClutterParams, without_clutter
from romap.grids.occupancy import OccupancyGrid
from romap.grids.read import read_grid
from romap.grids.segments import GridSegmentParams, grid_segments
from romap.grids.shadows import without_shadows
from romap.grids.skeleton import SkeletonParams, corridor_runs
from romap.segment_map import SegmentMap


@dataclass(frozen=True)
class GridParams:
    """The parameters of every stage of the grid path (see each class for units and defaults)."""

    clean: CleanParams = field(default_factory=CleanParams)
    segments: GridSegmentParams = field(default_factory=GridSegmentParams)
    clutter: ClutterParams = field(default_factory=ClutterParams)
    doors: DoorLineParams = field(default_factory=DoorLineParams)
    regions: Any = None  #: :class:`romap.regions.RegionParams`; None for its defaults
    skeleton: SkeletonParams = field(default_factory=SkeletonParams)
    #: cells of finer grids are merged for region finding up to this size (m); see coarse.py
    working_resolution: float = WORKING_RESOLUTION


@dataclass
class GridMap:
    """What the grid path found.

    Attributes:
        seg_map: segments with hallways, sides, regions, region table and wall groups.
        grid: the grid as read and tidied.
        cells: (H, W) region id of every free cell of ``grid`` (``NO_REGION`` elsewhere).
        doorways: :class:`romap.regions.Doorway` openings between regions.
        notes: one-line remarks for the user.
    """

    seg_map: SegmentMap
    grid: OccupancyGrid
    cells: np.ndarray
    doorways: list[Any] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)


def regions_of(grid: OccupancyGrid, seg_map: SegmentMap,
               params: GridParams | None = None) -> GridMap:
    """Regions and doorways of a tidied grid and its segments (no robot path)."""
    from romap.regions import RegionParams, find_regions  # noqa: PLC0415  (on demand)
    from romap.regions.doorways import find_doorways  # noqa: PLC0415

    p = params or GridParams()
    factor = coarsening_factor(grid.resolution, p.working_resolution)
    open_space = without_shadows(without_clutter(grid, p.clutter))
    free = coarsen(open_space, factor)
    closed_free, closed = close_lines(free, door_lines(open_space, seg_map, p.doors))
    region_params = p.regions or RegionParams()
    runs = corridor_runs(closed_free, region_params.trajectory, p.skeleton)
    found = find_regions(closed_free, seg_map, None, region_params, runs=runs)
    coarse_cells = reopen(found.cells, closed)
    cells = refine_labels(coarse_cells, grid, factor)
    notes = [n for n in found.notes if not n.startswith("no robot path")]
    return GridMap(found.seg_map, grid, cells, find_doorways(free, coarse_cells), notes)


def extract_grid_map(path: str | Path, resolution: float | None = None,
                     params: GridParams | None = None, *, progress: bool = False) -> GridMap:
    """The segment map, regions and doorways of a grid file (see the module docstring)."""
    p = params or GridParams()
    grid = read_grid(path, resolution)
    if progress:
        h, w = grid.shape
        print(f"{Path(path).name}: {w} x {h} cells of {grid.resolution:g} m; finding walls, "
              "regions and doorways ...", file=sys.stderr)
    grid = clean_grid(grid, p.clean)
    seg_map = grid_segments(grid, p.segments, source=str(path))
    result = regions_of(grid, seg_map, p)
    if len(seg_map) == 0:
        result.notes.append(f"no wall of at least {p.segments.min_length:g} m faces free space "
                            "in the grid; the map is empty")
    return result


@dataclass
class GridMapResult:
    """What ``map_grid`` wrote, with the labelled map."""

    grid_map: GridMap
    map_path: Path
    regions_path: Path
    overview_path: Path
    hallway_paths: list[Path]


def map_grid(path: str | Path, out_dir: str | Path, model: Any = None, *,
             resolution: float | None = None, progress: bool = False,
             image_format: str = "png", params: GridParams | None = None) -> GridMapResult:
    """Extract, label every hallway, and write the map, its regions and pictures to ``out_dir``.

    ``model`` is a model file, a labeller with ``predict``, or None for romap's default model;
    the output folder and the model are checked before the grid is read.
    """
    from romap import pipeline  # noqa: PLC0415
    from romap.grids.plot import plot_grid_map  # noqa: PLC0415
    from romap.grids.regions_file import write_regions  # noqa: PLC0415
    from romap.plot import picture_format, plot_map  # noqa: PLC0415

    try:  # a format the hallway pictures cannot take fails before any work
        picture_format(f"hallway_0.{image_format}")
    except InputError:
        raise RomapError(f"--format {image_format}: hallway pictures cannot be written in this "
                         "format") from None
    out = pipeline.prepare_out_dir(out_dir)
    labeler = pipeline.resolve_labeler(model)
    found = extract_grid_map(path, resolution, params, progress=progress)
    found.seg_map = pipeline.label_hallways(found.seg_map, labeler, progress=progress)
    map_path = out / "map.json"
    pipeline.write_map_json(found.seg_map, map_path)
    regions_path = out / "regions.json"
    write_regions(found, regions_path)
    overview = out / f"overview.{image_format}"
    plot_grid_map(found, overview, title=f"{Path(path).name}: {len(found.seg_map)} segments, "
                  f"{len(found.seg_map.region_table)} regions, {len(found.doorways)} doorways")
    hallway_paths = []
    for h in found.seg_map.hallway_ids:
        picture = out / f"hallway_{h}.{image_format}"
        hallway = found.seg_map.hallway(h)
        plot_map(hallway, picture, show_truth=hallway.has_truth,
                 title=f"{Path(path).name}: hallway {h}, width "
                 f"{found.seg_map.frames[h].width:.2f} m")
        hallway_paths.append(picture)
    return GridMapResult(found, map_path, regions_path, overview, hallway_paths)
