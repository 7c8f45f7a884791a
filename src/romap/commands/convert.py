"""``romap convert IN OUT``: rewrite a segment map in another format, chosen by extension."""

from __future__ import annotations

import argparse

from romap.commands._common import add_scale, add_verb
from romap.io.formats import MAP_FORMATS, read_map, write_map


def register(subparsers: argparse._SubParsersAction) -> None:
    """Add the ``convert`` verb."""
    kinds = ", ".join(f"{ext} ({what})" for ext, what in MAP_FORMATS.items())
    parser = add_verb(subparsers, "convert", "convert a segment map between formats",
                      description=f"Convert a segment map between formats, chosen by file "
                      f"extension: {kinds}. .map files hold one label column and no "
                      "marginals; .csv files hold no hallway frames (they are re-estimated).")
    parser.add_argument("input", metavar="IN", help="map to read (.map, .json or .csv)")
    parser.add_argument("output", metavar="OUT",
                        help="map to write (.map, .json or .csv), replaced atomically")
    add_scale(parser)
    parser.add_argument("--predicted", action="store_true",
                        help="when writing a .map file, write the predicted labels instead of "
                        "the true ones")
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Read IN, write OUT."""
    seg_map = read_map(args.input, scale=args.scale)
    write_map(seg_map, args.output, scale=args.scale, use_predicted=args.predicted)
    print(f"wrote {len(seg_map)} segments to {args.output}")
    return 0
