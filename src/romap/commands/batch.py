"""``romap batch LOG... --out DIR``: map many logs, on a local pool or a Dask cluster."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from romap.commands._common import add_jobs, add_out, add_quiet, add_seed, add_verb
from romap.commands._log_options import LOG_HELP, add_align_option, add_log_options, log_options
from romap.errors import InputError
from romap.io.atomic import read_text


def register(subparsers: argparse._SubParsersAction) -> None:
    """Add the ``batch`` verb."""
    parser = add_verb(
        subparsers, "batch", "map many logs (local process pool or Dask cluster)",
        "Map every log as `romap map` does, each into DIR/NAME/ (NAME from the log's file "
        "name, with -2, -3 ... for repeats), and write DIR/summary.json and DIR/summary.csv "
        "with one entry per log. One bad log never stops the others; the exit status is 1 "
        "when any log failed.")
    parser.add_argument("logs", metavar="LOG", nargs="*", help=LOG_HELP)
    parser.add_argument("--list", metavar="FILE", default=None,
                        help="text file naming more logs, one per line (# comments and blank "
                        "lines skipped; relative paths are relative to FILE's folder)")
    add_out(parser, "folder to write one sub-folder per log and the summary to")
    parser.add_argument("--model", "-m", default=None, metavar="MODEL",
                        help="trained model file (romap train); default: the shipped model")
    parser.add_argument("--format", choices=("png", "svg", "pdf"), default="png",
                        help="picture format")
    parser.add_argument("--scheduler", default=None, metavar="local|ADDRESS",
                        help="Dask: 'local' starts a LocalCluster of --jobs workers, an address "
                        "(tcp://host:8786) uses a running cluster (pip install 'romap[dask]'); "
                        "default: a local process pool of --jobs processes")
    add_jobs(parser)
    parser.add_argument("--resume", action="store_true",
                        help="skip logs whose folder already holds a complete map of the same "
                        "log file (same path, size and modification time)")
    add_seed(parser)
    add_quiet(parser)
    add_align_option(parser)
    add_log_options(parser, positional=False)
    parser.set_defaults(func=run)


def read_log_list(path: str) -> list[str]:
    """The logs named in a list file, resolved against the file's folder."""
    base = Path(path).parent
    logs = []
    for line in read_text(path).splitlines():
        entry = line.strip()
        if not entry or entry.startswith("#"):
            continue
        logs.append(entry if Path(entry).is_absolute() else str(base / entry))
    if not logs:
        raise InputError(path, "the list names no logs")
    return logs


def run(args: argparse.Namespace) -> int:
    """Map the logs, print one line per failure and a summary; 1 when any failed."""
    from romap.batch import run_batch  # noqa: PLC0415

    logs = list(args.logs) + (read_log_list(args.list) if args.list else [])
    if args.align:
        from romap.align._backend import require_slam  # noqa: PLC0415

        require_slam()  # once, before any log
    result = run_batch(logs, args.out, model=args.model, seed=args.seed,
                       image_format=args.format, log_options=log_options(args),
                       scheduler=args.scheduler, jobs=args.jobs, resume=args.resume,
                       progress=not args.quiet, align=args.align)
    for outcome in result.outcomes:
        if outcome.status != "ok":
            print(f"romap batch: failed: {outcome.error}", file=sys.stderr)
        for line in outcome.warnings:
            print(f"romap batch: warning: {outcome.log}: {line}", file=sys.stderr)
    if not args.quiet:
        resumed = sum(o.resumed for o in result.outcomes)
        done = len(result.outcomes) - result.failed
        note = f" ({resumed} already complete)" if resumed else ""
        print(f"{done} of {len(result.outcomes)} logs mapped{note}, {result.failed} failed "
              f"-> {result.summary_path}")
    return 1 if result.failed else 0
