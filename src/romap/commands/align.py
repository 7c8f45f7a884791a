"""``romap align LOG --out ALIGNED [--trajectory TRAJ.tum] [--plot FILE]``: raw odometry to
corrected poses (scan registration, loop closures, pose graph), written as a CARMEN log."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from romap.commands._common import add_out, add_plot, add_verb
from romap.commands._log_options import add_log_options, read_args_log


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = add_verb(
        subparsers, "align", "correct a laser log's poses (raw odometry to an aligned map)",
        "Register every scan onto a local map with odometry as the initial guess, verify loop "
        "closures by registration, optimise the pose graph, and write the same scans with "
        "corrected poses as a CARMEN log that every romap verb reads. Needs romap[slam].")
    add_log_options(parser, trajectory_flag="--input-trajectory")
    add_out(parser, "aligned CARMEN log to write (gzipped when the name ends in .gz)")
    parser.add_argument("--trajectory", "-t", default=None, metavar="TUM", dest="trajectory_out",
                        help="also write the corrected trajectory, one TUM line per scan")
    add_plot(parser, "also write a picture: map before and after, loop closures (.png, .svg)")
    parser.add_argument("--quiet", "-q", action="store_true", help="no progress bar or summary")
    parser.set_defaults(func=run)


def _check_outputs(args: argparse.Namespace) -> None:
    from romap.evaluation.output import check_output_path  # noqa: PLC0415
    from romap.plot.save import picture_format  # noqa: PLC0415

    check_output_path(args.out)
    if args.trajectory_out is not None:
        check_output_path(args.trajectory_out)
    if args.plot is not None:
        picture_format(args.plot)
        check_output_path(args.plot)


def run(args: argparse.Namespace) -> int:
    from romap.align import align_log  # noqa: PLC0415  (keep `romap --help` fast)
    from romap.align._backend import require_slam  # noqa: PLC0415
    from romap.align.output import write_aligned_log, write_trajectory  # noqa: PLC0415
    from romap.align.score import score_log  # noqa: PLC0415

    _check_outputs(args)
    require_slam()
    log = read_args_log(args, progress=not args.quiet)
    result = align_log(log, progress=not args.quiet)
    for line in result.warnings:
        print(f"romap align: warning: {line}", file=sys.stderr)
    write_aligned_log(result.log, args.out)
    if args.trajectory_out is not None:
        write_trajectory(result.log, args.trajectory_out)
    if args.plot is not None:
        from romap.align.plot import plot_alignment  # noqa: PLC0415

        plot_alignment(result, args.plot, title=f"{Path(args.log).name}: {len(log)} scans, "
                       f"{len(result.accepted_loops)} loop closures")
    if not args.quiet:
        before, after = score_log(log), score_log(result.log)
        tried = len(result.loops)
        accepted = len(result.accepted_loops)
        print(f"{len(log)} scans, loop closures: {accepted} accepted, {tried - accepted} "
              f"rejected ({len(result.contradicted)} contradicting the map); alignment score "
              f"{before:.2f} -> {after:.2f} -> {args.out}")
    return 0
