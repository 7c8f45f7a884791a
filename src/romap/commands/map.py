"""``romap map LOG [--model MODEL] --out DIR``: a log to labelled hallway maps with pictures."""

from __future__ import annotations

import argparse
import sys

import numpy as np

from romap.commands._common import add_out, add_seed, add_verb
from romap.commands._log_options import add_align_option, add_log_options, log_options
from romap.commands.extract import empty_map_note
from romap.labels import Label


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = add_verb(
        subparsers, "map", "laser log to a labelled map: extract, find hallways, label, draw",
        "Extract the segment map of a CARMEN log or ROS bag, label every hallway's segments "
        "Wall / Door / Other, and write DIR/map.json, DIR/overview.EXT and DIR/hallway_H.EXT.")
    add_log_options(parser)
    add_align_option(parser)
    parser.add_argument("--model", "-m", default=None, metavar="MODEL",
                        help="trained model file (romap train); default: the default model "
                        "shipped with romap (trained on the paper's four maps)")
    add_out(parser, "folder to write the map and pictures to")
    parser.add_argument("--format", choices=("png", "svg", "pdf"), default="png",
                        help="picture format")
    add_seed(parser)
    parser.add_argument("--quiet", "-q", action="store_true", help="no progress bar or summary")
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from romap import pipeline  # noqa: PLC0415  (keep `romap --help` fast)

    # Output folder and model first: a bad --out or --model is reported before extraction.
    if args.align:
        from romap.align._backend import require_slam  # noqa: PLC0415

        require_slam()
    pipeline.prepare_out_dir(args.out)
    labeler = pipeline.resolve_labeler(args.model)
    if hasattr(labeler, "seed"):
        labeler.seed = args.seed
    result = pipeline.map_log(args.log, args.out, labeler, progress=not args.quiet,
                              image_format=args.format, log_options=log_options(args),
                              align=args.align)
    for line in result.warnings:
        print(f"romap map: warning: {line}", file=sys.stderr)
    seg_map = result.seg_map
    if len(seg_map) == 0:
        print(f"romap map: note: {empty_map_note(args.log)}", file=sys.stderr)
    else:
        from romap.align.score import warning_line  # noqa: PLC0415

        warning = warning_line(result.misalignment_score, "map")
        if warning:
            print(f"romap map: {warning}", file=sys.stderr)
    if not args.quiet:
        counts = ", ".join(f"{int(np.sum(seg_map.labels == lab))} {lab.code}" for lab in Label)
        summary = f"{len(seg_map)} segments, {len(seg_map.hallway_ids)} hallways, labels: {counts}"
        print(f"{summary} -> {result.map_path.parent}/")
    return 0
