"""``romap map LOG [--model MODEL] --out DIR``: a log to labelled hallway maps with pictures."""

from __future__ import annotations

import argparse
import sys

import numpy as np

from romap.commands._common import add_out, add_seed, add_verb
from romap.commands._log_options import add_log_options, log_options
from romap.commands.extract import empty_map_note
from romap.errors import RomapError
from romap.inference.convergence import convergence_notes
from romap.labels import Label


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = add_verb(
        subparsers, "map", "laser log to a labelled map: extract, find hallways, label, draw",
        "Extract the segment map of a CARMEN log or ROS bag, label every hallway's segments "
        "Wall / Door / Other, and write DIR/map.json, DIR/overview.EXT and DIR/hallway_H.EXT.")
    add_log_options(parser)
    parser.add_argument("--model", "-m", default=None, metavar="MODEL",
                        help="trained model file (romap train); default: the default model "
                        "shipped with romap (trained on the paper's four maps)")
    add_out(parser, "folder to write the map and pictures to")
    parser.add_argument("--format", choices=("png", "svg", "pdf"), default="png",
                        help="picture format")
    add_seed(parser)
    parser.add_argument("--chains", type=int, default=None,
                        help="Gibbs chains per hallway; None: the model's setting")
    parser.add_argument("--block-every", type=int, default=None, metavar="SWEEPS",
                        help="sweeps between block-move passes (0: none); None: the model's "
                        "(docs/sampler.md: 8 chains and 25 make labels seed-independent on "
                        "the shared logs, at several times the cost)")
    parser.add_argument("--quiet", "-q", action="store_true", help="no progress bar or summary")
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from romap import pipeline  # noqa: PLC0415  (keep `romap --help` fast)

    if (args.chains is not None and args.chains < 1) or (args.block_every or 0) < 0:
        msg = f"need --chains >= 1 and --block-every >= 0, got {args.chains}, {args.block_every}"
        raise RomapError(msg)
    # Output folder and model first: a bad --out or --model is reported before extraction.
    pipeline.prepare_out_dir(args.out)
    labeler = pipeline.resolve_labeler(args.model)
    if hasattr(labeler, "seed"):
        labeler.seed = args.seed
    for name, value in (("n_chains", args.chains), ("block_every", args.block_every)):
        if value is not None and hasattr(labeler, name):
            setattr(labeler, name, value)
    with convergence_notes("map"):
        result = pipeline.map_log(args.log, args.out, labeler, progress=not args.quiet,
                                  image_format=args.format, log_options=log_options(args))
    seg_map = result.seg_map
    if len(seg_map) == 0:
        print(f"romap map: note: {empty_map_note(args.log)}", file=sys.stderr)
    if not args.quiet:
        counts = ", ".join(f"{int(np.sum(seg_map.labels == lab))} {lab.code}" for lab in Label)
        summary = f"{len(seg_map)} segments, {len(seg_map.hallway_ids)} hallways, labels: {counts}"
        print(f"{summary} -> {result.map_path.parent}/")
    return 0
