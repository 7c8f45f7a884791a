"""``romap extract LOG --out MAP.json [--plot FILE]``: a log's fused segment map with regions."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from romap.commands._common import add_out, add_plot, add_points, add_quiet, add_verb, note, say
from romap.commands._grid_input import add_grid_options, is_grid_input
from romap.commands._log_options import add_align_option, add_log_options, log_options
from romap.segment_map import NO_HALLWAY


def empty_map_note(log: str) -> str:
    """Why a map came out empty (e.g. a one-scan log), for a one-line note on stderr."""
    from romap.scans.fusion import FusionParams  # noqa: PLC0415

    return (f"no segments were extracted from {log}; the map is empty (a segment must be seen "
            f"in at least {FusionParams().min_scans} scans)")


def _check_outputs(out: str, plot: str | None) -> None:
    """Fail on a bad output or picture extension before the (long) extraction."""
    from romap.errors import RomapError  # noqa: PLC0415
    from romap.picture_names import PICTURE_FORMATS  # noqa: PLC0415

    try:
        from romap.io.formats import map_format  # noqa: PLC0415
    except ImportError:
        pass
    else:
        map_format(out)
    if plot is not None and Path(plot).suffix.lower() not in PICTURE_FORMATS:
        msg = (f"{plot}: cannot write a picture with extension {Path(plot).suffix!r}, expected "
               f"one of {', '.join(PICTURE_FORMATS)}")
        raise RomapError(msg)
    from romap.evaluation.output import check_output_path  # noqa: PLC0415

    for path in (out, plot):
        if path is not None:
            check_output_path(path)


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = add_verb(
        subparsers, "extract", "extract a segment map with its regions from a laser log",
        "Read a CARMEN log or ROS bag, extract line segments from every scan, fuse them across "
        "scans into one map, ray-cast the scans into an occupancy grid and put every segment "
        "in a region: a hallway, a room or a hall; or read an occupancy grid (map_server "
        ".yaml, .pgm/.png image) and find its walls and regions.")
    add_log_options(parser)
    add_align_option(parser)
    add_grid_options(parser)
    add_out(parser, "map file to write (.json; .csv and .map also work)")
    add_plot(parser, "also write an overview picture of the map (.png, .svg or .pdf)")
    add_points(parser)
    add_quiet(parser)
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from romap.align.score import warning_line  # noqa: PLC0415  (keep `romap --help` fast)
    from romap.pipeline import (  # noqa: PLC0415
        align_scans,
        extract_regions,
        load_log,
        misalignment_of,
        region_summary,
        trajectory_of,
        write_map_json,
    )

    _check_outputs(args.out, args.plot)
    if is_grid_input(args):
        from romap.commands._grid_input import run_extract  # noqa: PLC0415

        return run_extract(args)
    if args.align:
        from romap.align._backend import require_slam  # noqa: PLC0415

        require_slam()
    log = load_log(args.log, progress=not args.quiet, **log_options(args))
    if args.align:
        log, warnings = align_scans(log, progress=not args.quiet)
        for line in warnings:
            print(f"romap extract: warning: {line}", file=sys.stderr)
    found = extract_regions(log)
    seg_map = found.seg_map
    score = misalignment_of(log, seg_map)
    from romap.io.output_set import OutputSet  # noqa: PLC0415

    with OutputSet() as outputs:  # the map and its picture are replaced together
        write_map_json(seg_map, outputs.path(args.out), misalignment_score=score)
        if args.plot:
            from romap.plot.overview import plot_overview  # noqa: PLC0415

            plot_overview(seg_map, outputs.path(args.plot), trajectory=trajectory_of(log),
                          points=log.all_points() if args.points else None,
                          title=f"{Path(args.log).name}: {len(seg_map)} segments, "
                          f"{region_summary(seg_map)}")
        outputs.commit()
    if len(seg_map) == 0:
        note(args, "extract", empty_map_note(args.log))
    elif (warning := warning_line(score, "extract")) is not None:
        print(f"romap extract: {warning}", file=sys.stderr)
    for text in found.notes:
        note(args, "extract", text)
    n_in = int((seg_map.hallways != NO_HALLWAY).sum())
    say(args, f"{len(log)} scans -> {len(seg_map)} segments, {region_summary(seg_map)} "
        f"({n_in} segments in hallways), misalignment score {score:.2f} -> {args.out}"
        + (f", picture {args.plot}" if args.plot else ""))
    return 0
