"""``romap map LOG [--model MODEL] --out DIR``: a log to labelled hallway maps with pictures."""

from __future__ import annotations

import argparse
import sys

from romap.commands._common import (
    add_force,
    add_out,
    add_plot,
    add_points,
    add_quiet,
    add_seed,
    add_verb,
    check_picture,
    note,
    say,
)
from romap.commands._grid_input import add_grid_options, is_grid_input
from romap.commands._log_options import add_align_option, add_log_options, log_options
from romap.commands._summary import map_summary_lines
from romap.commands.extract import empty_map_note
from romap.errors import RomapError
from romap.inference.convergence import convergence_notes


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = add_verb(
        subparsers, "map", "laser log to a labelled map: extract, find regions, label, draw",
        "Extract the segment map of a CARMEN log or ROS bag, find its hallways, rooms and halls, "
        "label every region's segments Wall / Door / Other, and write DIR/map.json, "
        "DIR/overview.EXT, DIR/hallway_H.EXT and one DIR/room_R.EXT or DIR/hall_R.EXT per room "
        "and hall. The files of one run replace those of the "
        "previous run in DIR together (DIR/.romap-manifest.json lists them). An occupancy grid "
        "(map_server .yaml, .pgm/.png image) also gives DIR/regions.json.")
    add_log_options(parser)
    add_align_option(parser)
    add_grid_options(parser)
    parser.add_argument("--model", "-m", default=None, metavar="MODEL",
                        help="trained model file (romap train); default: the default model "
                        "shipped with romap (trained on the paper's four maps)")
    add_out(parser, "folder to write the map and pictures to")
    parser.add_argument("--format", choices=("png", "svg", "pdf"), default="png",
                        help="picture format")
    add_points(parser)
    add_plot(parser, "also write the overview picture to FILE, outside DIR")
    parser.add_argument("--pictures", choices=("all", "overview", "none"), default="all",
                        help="pictures to draw: all, the overview only (no hallway, room or "
                        "hall pictures; faster on large buildings) or none")
    add_seed(parser)
    parser.add_argument("--chains", type=int, default=None,
                        help="Gibbs chains per hallway; None: the model's setting")
    parser.add_argument("--block-every", type=int, default=None, metavar="SWEEPS",
                        help="sweeps between block-move passes (0: none); None: the model's "
                        "(docs/sampler.md: 8 chains and 25 make labels seed-independent on "
                        "the shared logs, at several times the cost)")
    add_force(parser)
    add_quiet(parser)
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from romap import pipeline  # noqa: PLC0415  (keep `romap --help` fast)
    from romap.io.output_set import OutputSet  # noqa: PLC0415

    check_picture(args.plot)
    if (args.chains is not None and args.chains < 1) or (args.block_every or 0) < 0:
        msg = f"need --chains >= 1 and --block-every >= 0, got {args.chains}, {args.block_every}"
        raise RomapError(msg)
    if is_grid_input(args):
        from romap.commands._grid_input import run_map  # noqa: PLC0415

        return run_map(args)
    # Output folder and model first: a bad --out or --model is reported before extraction.
    if args.align:
        from romap.align._backend import require_slam  # noqa: PLC0415

        require_slam()
    with OutputSet(args.out, force=args.force) as outputs, OutputSet() as picture:
        labeler = pipeline.resolve_labeler(args.model)
        if hasattr(labeler, "seed"):
            labeler.seed = args.seed
        for name, value in (("n_chains", args.chains), ("block_every", args.block_every)):
            if value is not None and hasattr(labeler, name):
                setattr(labeler, name, value)
        with convergence_notes("map"):
            result = pipeline.map_log(args.log, outputs.staging_folder(), labeler,
                                      progress=not args.quiet, image_format=args.format,
                                      log_options=log_options(args), points=args.points,
                                      pictures=args.pictures, align=args.align)
        if args.plot is not None:
            from romap.plot.overview import plot_overview  # noqa: PLC0415

            plot_overview(result.seg_map, picture.path(args.plot))
        outputs.commit()
        picture.commit()
    for line in result.warnings:
        print(f"romap map: warning: {line}", file=sys.stderr)
    seg_map = result.seg_map
    if len(seg_map) == 0:
        note(args, "map", empty_map_note(args.log))
    else:
        from romap.align.score import warning_line  # noqa: PLC0415

        warning = warning_line(result.misalignment_score, "map")
        if warning:
            print(f"romap map: {warning}", file=sys.stderr)
    for text in result.notes:
        note(args, "map", text)
    for line in map_summary_lines(seg_map, n_scans=result.n_scans, skipped=result.skipped):
        say(args, line)
    say(args, f"wrote {len(outputs.targets)} files to {args.out}/"
        + (f" and {args.plot}" if args.plot else ""))
    if len(seg_map) and not (seg_map.labels >= 0).any():
        note(args, "map", "no segment was labelled: no hallway or region was found (segments "
             "in none stay unlabelled)")
    return 0
