"""The grid input of ``romap map`` and ``romap extract``: a map_server YAML file or a floor image
(PGM / PNG) in place of a robot log, with ``--resolution`` for bare images."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

from romap.commands._log_options import log_options
from romap.errors import RomapError
from romap.labels import Label

GRID_HELP = ("an occupancy-grid map in place of LOG: ROS map_server YAML (.yaml) or a floor "
             "image (.pgm, .png) with --resolution")


def add_grid_options(parser: argparse.ArgumentParser) -> None:
    """Add ``--resolution`` (bare floor images) to a verb that takes LOG."""
    group = parser.add_argument_group("reading an occupancy grid", GRID_HELP)
    group.add_argument("--resolution", type=float, default=None, metavar="METRES",
                       help="metres per pixel of a bare .pgm/.png floor image (its bottom-left "
                       "corner at 0, 0); not for .yaml maps, which give their own")


def is_grid_input(args: argparse.Namespace) -> bool:
    """Whether LOG names a grid; log-only options with a grid, or --resolution with a log, are
    refused in one line."""
    from romap.grids.read import is_grid_path  # noqa: PLC0415

    grid = is_grid_path(args.log)
    if grid and log_options(args):
        flags = ", ".join(f"--{k.replace('_', '-')}" for k in log_options(args))
        msg = f"{args.log}: {flags} read(s) robot logs, not occupancy grids"
        raise RomapError(msg)
    if not grid and args.resolution is not None:
        msg = (f"{args.log}: --resolution is for occupancy-grid images (.pgm, .png), not robot "
               "logs")
        raise RomapError(msg)
    return grid


def _notes(verb: str, notes: list[str]) -> None:
    for note in notes:
        print(f"romap {verb}: note: {note}", file=sys.stderr)


def run_map(args: argparse.Namespace) -> int:
    """``romap map GRID``: labelled map, regions and pictures in ``--out``."""
    from romap import pipeline  # noqa: PLC0415
    from romap.grids.mapping import map_grid  # noqa: PLC0415
    from romap.io.output_set import OutputSet  # noqa: PLC0415

    # As for logs: the run's files appear together, a failed run leaves no folder behind.
    with OutputSet(args.out, force=args.force) as outputs:
        labeler = pipeline.resolve_labeler(args.model)
        if hasattr(labeler, "seed"):
            labeler.seed = args.seed
        result = map_grid(args.log, outputs.staging_folder(), labeler,
                          resolution=args.resolution, progress=not args.quiet,
                          image_format=args.format)
        outputs.commit()
    found = result.grid_map
    _notes("map", found.notes)
    if not args.quiet:
        seg_map = found.seg_map
        counts = ", ".join(f"{int(np.sum(seg_map.labels == lab))} {lab.code}" for lab in Label)
        kinds = [r.kind for r in seg_map.region_table.values()]
        print(f"{len(seg_map)} segments, {len(seg_map.hallway_ids)} hallways, "
              f"{kinds.count('room')} rooms, {kinds.count('hall')} halls, "
              f"{len(found.doorways)} doorways, labels: {counts} -> {args.out}/")
    return 0


def run_extract(args: argparse.Namespace) -> int:
    """``romap extract GRID --out MAP``: segments with hallways and regions; ``--plot``."""
    from romap.grids.mapping import extract_grid_map  # noqa: PLC0415
    from romap.io.output_set import OutputSet  # noqa: PLC0415
    from romap.pipeline import write_map_json  # noqa: PLC0415

    found = extract_grid_map(args.log, args.resolution)
    with OutputSet() as outputs:  # the map and its picture are replaced together
        write_map_json(found.seg_map, outputs.path(args.out))
        if args.plot:
            from romap.grids.plot import plot_grid_map  # noqa: PLC0415

            plot_grid_map(found, outputs.path(args.plot), title=f"{Path(args.log).name}: "
                          f"{len(found.seg_map)} segments, {len(found.seg_map.region_table)} "
                          "regions")
        outputs.commit()
    _notes("extract", found.notes)
    if not args.quiet:
        h, w = found.grid.shape
        print(f"{w} x {h} grid -> {len(found.seg_map)} segments, "
              f"{len(found.seg_map.hallway_ids)} hallways, "
              f"{len(found.seg_map.region_table)} regions, {len(found.doorways)} doorways "
              f"-> {args.out}")
    return 0
