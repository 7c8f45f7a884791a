"""``romap plot MAP --out FILE``: draw a labelled map like the paper's Figure 1 (PNG or SVG)."""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from romap.commands._common import add_out, add_quiet, add_scale, add_verb, say
from romap.errors import InputError
from romap.io.formats import read_map
from romap.io.output_set import OutputSet
from romap.plot import picture_format, plot_map


def register(subparsers: argparse._SubParsersAction) -> None:
    """Add the ``plot`` verb."""
    parser = add_verb(subparsers, "plot", "draw a segment map, one panel per hallway",
                      description="Draw a segment map like the paper's Figure 1: walls dashed, "
                      "doors thick red, others thin green, one panel per hallway in its own "
                      "frame (metres). With true and predicted labels, each hallway gets a truth "
                      "row and a prediction row with mistakes circled.")
    parser.add_argument("map", metavar="MAP", help="segment map file (.map, .json or .csv)")
    add_out(parser, "picture to write, .png, .svg or .pdf by extension (replaced atomically)")
    add_scale(parser)
    parser.add_argument("--title", default=None,
                        help="figure title; None means the name of the MAP file")
    parser.add_argument("--no-truth", action="store_true",
                        help="leave out the rows of true labels (an error if MAP has no "
                        "predicted labels)")
    parser.add_argument("--confidence", action="store_true",
                        help="draw each predicted segment as opaque as the marginal "
                        "probability of its label (an error if MAP has no marginals)")
    add_quiet(parser)
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Read MAP and write the picture."""
    picture_format(args.out)  # reject a bad extension before reading anything
    seg_map = read_map(args.map, scale=args.scale)
    if args.confidence and seg_map.marginals is None:
        raise InputError(args.map, "--confidence needs marginals, and this map has none")
    if args.no_truth and not np.any(seg_map.labels >= 0):
        raise InputError(args.map, "--no-truth leaves nothing to draw: this map has no "
                         "predicted labels")
    title = args.title if args.title is not None else Path(args.map).name
    with OutputSet() as outputs:  # all pages of a large map, or none
        pages = plot_map(seg_map, outputs.path(args.out), title=title,
                         show_truth=not args.no_truth, confidence_alpha=args.confidence)
        outputs.commit()
    say(args, f"wrote {', '.join(str(outputs.target_of(p)) for p in pages)}")
    return 0
