"""``romap extract LOG --out MAP.json [--plot FILE]``: a log's fused segment map with hallways."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from romap.commands._common import add_out, add_plot, add_verb
from romap.commands._grid_input import add_grid_options, is_grid_input
from romap.commands._log_options import add_log_options, log_options
from romap.segment_map import NO_HALLWAY


def empty_map_note(log: str) -> str:
    """Why a map came out empty (e.g. a one-scan log), for a one-line note on stderr."""
    from romap.scans.fusion import FusionParams  # noqa: PLC0415

    return (f"no segments were extracted from {log}; the map is empty (a segment must be seen "
            f"in at least {FusionParams().min_scans} scans)")


def _check_outputs(out: str, plot: str | None) -> None:
    """Fail on a bad output or picture extension before the (long) extraction."""
    from romap.errors import RomapError  # noqa: PLC0415
    from romap.scans.overview_plot import PICTURE_SUFFIXES  # noqa: PLC0415

    try:
        from romap.io.formats import map_format  # noqa: PLC0415
    except ImportError:
        pass
    else:
        map_format(out)
    if plot is not None and Path(plot).suffix.lower() not in PICTURE_SUFFIXES:
        msg = (f"{plot}: cannot write a picture with extension {Path(plot).suffix!r}, expected "
               f"one of {', '.join(PICTURE_SUFFIXES)}")
        raise RomapError(msg)
    from romap.evaluation.output import check_output_path  # noqa: PLC0415

    for path in (out, plot):
        if path is not None:
            check_output_path(path)


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = add_verb(
        subparsers, "extract", "extract a segment map with hallways from a laser log",
        "Read a CARMEN log or ROS bag, extract line segments from every scan, fuse them across "
        "scans into one map and find its hallways from the robot's straight runs; or read an "
        "occupancy grid (map_server .yaml, .pgm/.png image) and find its walls and regions.")
    add_log_options(parser)
    add_grid_options(parser)
    add_out(parser, "map file to write (.json; .csv and .map also work)")
    add_plot(parser, "also write an overview picture of the map (.png, .svg or .pdf)")
    parser.add_argument("--quiet", "-q", action="store_true", help="no progress bar or summary")
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from romap.pipeline import (  # noqa: PLC0415  (keep `romap --help` fast)
        extract_map,
        load_log,
        trajectory_of,
        write_map_json,
    )

    _check_outputs(args.out, args.plot)
    if is_grid_input(args):
        from romap.commands._grid_input import run_extract  # noqa: PLC0415

        return run_extract(args)
    log = load_log(args.log, progress=not args.quiet, **log_options(args))
    seg_map = extract_map(log)
    write_map_json(seg_map, args.out)
    if len(seg_map) == 0:
        print(f"romap extract: note: {empty_map_note(args.log)}", file=sys.stderr)
    if args.plot:
        from romap.scans.overview_plot import plot_overview  # noqa: PLC0415

        plot_overview(seg_map, args.plot, trajectory=trajectory_of(log),
                      title=f"{Path(args.log).name}: {len(seg_map)} segments, "
                      f"{len(seg_map.hallway_ids)} hallways")
    if not args.quiet:
        n_in = int((seg_map.hallways != NO_HALLWAY).sum())
        print(f"{len(log)} scans -> {len(seg_map)} segments, {len(seg_map.hallway_ids)} hallways "
              f"({n_in} segments in hallways) -> {args.out}")
    return 0
