"""``romap doors MAP``: list the doors of a labelled map for navigation (JSON or CSV)."""

from __future__ import annotations

import argparse

from romap.commands._common import add_quiet, add_scale, add_verb, say
from romap.errors import RomapError
from romap.io.formats import read_map


def register(subparsers: argparse._SubParsersAction) -> None:
    """Add the ``doors`` verb."""
    parser = add_verb(
        subparsers, "doors", "list the doors of a labelled map (centre, width, normal)",
        description="List the segments labelled Door: per door its id, centre, width, the unit "
        "normal pointing into its hallway, its hallway and region, and the Door marginal as "
        "confidence. Metres in the map frame. Without --out the list is printed as CSV.")
    parser.add_argument("map", metavar="MAP", help="labelled map (.json, .csv or .map)")
    parser.add_argument("--out", "-o", default=None, metavar="FILE",
                        help="write the list to FILE (.json or .csv), atomically; "
                        "default: print CSV to standard output")
    parser.add_argument("--truth", action="store_true",
                        help="list the true doors instead of the predicted ones")
    add_scale(parser)
    add_quiet(parser)
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Read MAP, write or print its doors."""
    from romap.export.doors import doors_to_csv, find_doors, write_doors  # noqa: PLC0415

    seg_map = read_map(args.map, scale=args.scale)
    labels = seg_map.true_labels if args.truth else seg_map.labels
    if not (labels >= 0).any():
        which = "true" if args.truth else "predicted"
        hint = "" if args.truth else " (run romap label first, or use --truth)"
        raise RomapError(f"{args.map}: the map has no {which} labels{hint}")
    doors = find_doors(seg_map, truth=args.truth)
    if args.out is None:
        print(doors_to_csv(doors), end="")
    else:
        write_doors(doors, args.out, source=str(args.map), frame=seg_map.frame)
        say(args, f"wrote {len(doors)} doors to {args.out}")
    return 0
