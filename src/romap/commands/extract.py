"""``romap extract LOG --out MAP.json [--plot FILE]``: a log's fused segment map with hallways."""

from __future__ import annotations

import argparse
from pathlib import Path

from romap.commands._common import add_out, add_plot, add_verb
from romap.segment_map import NO_HALLWAY


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = add_verb(
        subparsers, "extract", "extract a segment map with hallways from a laser log",
        "Read a CARMEN log (plain or compressed), extract line segments from every scan, fuse "
        "them across scans into one map and find its hallways from the robot's straight runs.")
    parser.add_argument("log", metavar="LOG", help="CARMEN log file (.log, .log.gz, ...)")
    add_out(parser, "map file to write (.json)")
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

    log = load_log(args.log, progress=not args.quiet)
    seg_map = extract_map(log)
    write_map_json(seg_map, args.out)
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
