"""``romap batch LOG... --out DIR``: many logs mapped as ``romap map`` maps one, each into its own
folder, on a local process pool or a Dask cluster, with ``summary.json`` and ``summary.csv``."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from romap.commands._common import add_jobs, add_out, add_seed, add_verb
from romap.errors import InputError, RomapError

HELP = "map many logs (local pool or Dask cluster) with a summary"


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = add_verb(
        subparsers, "batch", HELP,
        "Map every LOG (and every log listed in --list) as 'romap map' does, into "
        "DIR/NAME/ (NAME from the file name, -2, -3... for repeats), and write DIR/summary.json "
        "and DIR/summary.csv: status, one-line error, seconds, scans, segments and labelled "
        "share per log. One bad log never stops the others; the exit status is 1 when any "
        "failed.")
    parser.add_argument("logs", nargs="*", metavar="LOG", help="robot logs (CARMEN or ROS bag)")
    parser.add_argument("--list", default=None, metavar="FILE",
                        help="text file with one log path per line (# comments, blank lines "
                        "ignored; relative paths from the file's folder)")
    add_out(parser, "folder for the logs' folders and the summary")
    parser.add_argument("--scheduler", default=None, metavar="local|ADDRESS",
                        help="Dask: 'local' starts a LocalCluster of --jobs workers, an address "
                        "(tcp://host:8786) uses a running cluster; None: a local process pool")
    add_jobs(parser)
    parser.add_argument("--model", "-m", default=None, metavar="MODEL",
                        help="trained model file; default: the model shipped with romap")
    parser.add_argument("--resume", action="store_true",
                        help="skip logs whose folder holds a completed successful run")
    parser.add_argument("--pictures", choices=("all", "overview", "none"), default="all",
                        help="pictures per log, as in romap map")
    parser.add_argument("--format", choices=("png", "svg", "pdf"), default="png",
                        help="picture format")
    add_seed(parser)
    parser.add_argument("--quiet", "-q", action="store_true", help="no progress bar or summary")
    parser.set_defaults(func=run)


def read_list(path: str) -> list[str]:
    """Log paths of a ``--list`` file."""
    try:
        text = Path(path).read_text()
    except OSError as err:
        raise InputError(path, f"cannot read the list of logs: {err.strerror or err}") from None
    base = Path(path).parent
    lines = (line.split("#", 1)[0].strip() for line in text.splitlines())
    return [str(base / line) if not Path(line).is_absolute() else line for line in lines if line]


def run(args: argparse.Namespace) -> int:
    from romap.batch import LogJob, run_batch  # noqa: PLC0415  (keep `romap --help` fast)
    from romap.pipeline import resolve_labeler  # noqa: PLC0415

    logs = list(args.logs) + (read_list(args.list) if args.list else [])
    if not logs:
        msg = "no logs given: name them as arguments or in --list FILE"
        raise RomapError(msg)
    if args.jobs < 1:
        msg = f"--jobs must be at least 1, got {args.jobs}"
        raise RomapError(msg)
    if args.model is not None:
        resolve_labeler(args.model)  # a bad model fails once, before any log
    template = LogJob(log="", out_dir="", model=args.model, seed=args.seed,
                      pictures=args.pictures, image_format=args.format)
    records = run_batch(logs, args.out, scheduler=args.scheduler, jobs=args.jobs,
                        template=template, resume=args.resume, progress=not args.quiet)
    failed = [r for r in records if r["status"] != "ok"]
    for record in failed:
        print(f"romap batch: failed: {record['error']}", file=sys.stderr)
    if not args.quiet:
        print(f"{len(records) - len(failed)} of {len(records)} logs mapped -> "
              f"{Path(args.out) / 'summary.json'}")
    return 1 if failed else 0
