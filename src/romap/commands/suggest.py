"""``romap suggest MAP [--model M] [--n N]``: which segments to label next, one id a line.

The N segments without a true label whose labels would teach the model most, most informative
first (:mod:`romap.active.suggest`: marginal entropy, spread over hallway sides). ``romap view``
uses the same ranking for its "next" key.
"""

from __future__ import annotations

import argparse
import sys

from romap.commands._common import add_quiet, add_scale, add_seed, add_verb
from romap.errors import RomapError


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = add_verb(subparsers, "suggest", "print the ids of the segments worth labelling next",
                      "Label MAP with the model and print, one a line, the ids of the N "
                      "segments without a true label that would teach the model most (highest "
                      "marginal entropy, spread over hallway sides), most informative first.")
    parser.add_argument("map", metavar="MAP", help="map file (.json, .csv or .map)")
    parser.add_argument("--model", "-m", default=None,
                        help="fitted model file; None: the default model shipped with romap")
    parser.add_argument("--n", "-n", type=int, default=10, help="how many ids to print")
    add_seed(parser)
    add_scale(parser)
    add_quiet(parser)
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from romap.active.suggest import suggest_segments  # noqa: PLC0415
    from romap.io import read_map  # noqa: PLC0415
    from romap.labeler import Labeler  # noqa: PLC0415
    from romap.learning.defaults import default_model  # noqa: PLC0415

    if args.n < 1:
        msg = f"--n must be at least 1, got {args.n}"
        raise RomapError(msg)
    labeler = Labeler.load(args.model) if args.model is not None else default_model()
    labeler.seed = args.seed
    seg_map = read_map(args.map, scale=args.scale)
    ids = suggest_segments(seg_map, labeler, args.n)
    for seg_id in ids:
        print(seg_id)
    if len(ids) < args.n:
        print(f"romap suggest: note: only {len(ids)} segment(s) of {args.map} in a hallway have "
              "no true label", file=sys.stderr)
    return 0
