"""``romap convert IN OUT``: rewrite a segment map in another format, chosen by extension."""

from __future__ import annotations

import argparse

import numpy as np

from romap.commands._common import (
    add_plot,
    add_quiet,
    add_scale,
    add_verb,
    check_picture,
    note,
    say,
)
from romap.errors import RomapError
from romap.export import EXPORT_FORMATS, export_map, is_export
from romap.io.formats import MAP_FORMATS, map_format, read_map, write_map
from romap.io.output_set import OutputSet
from romap.segment_map import SegmentMap


def register(subparsers: argparse._SubParsersAction) -> None:
    """Add the ``convert`` verb."""
    kinds = ", ".join(f"{ext} ({what})" for ext, what in MAP_FORMATS.items())
    exports = ", ".join(f"{ext} ({what})" for ext, what in EXPORT_FORMATS.items())
    parser = add_verb(subparsers, "convert", "convert a segment map between formats",
                      description=f"Convert a segment map between formats, chosen by file "
                      f"extension: {kinds}. .map files hold one label column and no "
                      "marginals; .csv files hold no hallway frames (they are re-estimated). "
                      f"Exports (write only): {exports}.")
    parser.add_argument("input", metavar="IN", help="map to read (.map, .json or .csv)")
    parser.add_argument("output", metavar="OUT",
                        help="map to write (.map, .json, .csv, or an export: .geojson, "
                        ".mcap), replaced atomically")
    add_scale(parser)
    parser.add_argument("--predicted", action="store_true",
                        help="when writing a .map file, write the predicted labels instead of "
                        "the true ones (only with a .map OUT; a note on stderr says which "
                        "labels a .map OUT leaves out)")
    add_plot(parser, "also write a picture of the converted map to FILE")
    add_quiet(parser)
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Read IN, write OUT."""
    if is_export(args.output):
        if args.predicted:
            raise RomapError("--predicted applies only when writing a .map file")
        seg_map = read_map(args.input, scale=args.scale)
        export_map(seg_map, args.output)
        print(f"wrote {len(seg_map)} segments to {args.output}")
        return 0
    to_paper = map_format(args.output) == ".map"
    if args.predicted and not to_paper:
        raise RomapError(f"--predicted applies only when writing a .map file, not "
                         f"{map_format(args.output)} (which keeps both label columns)")
    check_picture(args.plot)
    seg_map = read_map(args.input, scale=args.scale)
    with OutputSet() as outputs:  # the map and its picture are replaced together
        write_map(seg_map, outputs.path(args.output), scale=args.scale,
                  use_predicted=args.predicted)
        if args.plot is not None:
            from romap.plot import plot_map  # noqa: PLC0415  (matplotlib only when drawing)

            plot_map(seg_map, outputs.path(args.plot))
        outputs.commit()
    say(args, f"wrote {len(seg_map)} segments to {args.output}")
    if args.plot is not None:
        say(args, f"wrote {args.plot}")
    if to_paper:
        dropped = dropped_labels_note(seg_map, use_predicted=args.predicted)
        if dropped:
            note(args, "convert", f"{args.output}: {dropped}")
    return 0


def dropped_labels_note(seg_map: SegmentMap, *, use_predicted: bool) -> str | None:
    """What a ``.map`` file (one label column) leaves out of ``seg_map``, or None if nothing."""
    kept, dropped = ("predicted", "true") if use_predicted else ("true", "predicted")
    left_out = seg_map.true_labels if use_predicted else seg_map.labels
    if not np.any(left_out >= 0):
        return None
    hint = "" if use_predicted else " (--predicted writes those instead)"
    return (f"a .map file holds one label column: wrote the {kept} labels, left out the "
            f"{dropped} ones{hint}")
