"""The ``romap`` command line: one verb per job, each verb a module in :mod:`romap.commands`.

A verb module defines ``register(subparsers)`` which adds its parser and sets ``func`` to a
callable taking the parsed arguments and returning an exit status. Errors meant for the user
(:class:`~romap.errors.RomapError`, missing files) are caught here once and printed as one line.
"""

from __future__ import annotations

import argparse
import importlib
import os
import pkgutil
import sys
from collections.abc import Sequence

from romap import __version__, commands
from romap.errors import RomapError


def build_parser() -> argparse.ArgumentParser:
    """The top-level parser with every verb found in :mod:`romap.commands`."""
    parser = argparse.ArgumentParser(
        prog="romap",
        description="Relational object maps: label the line segments of laser maps as "
        "Wall, Door or Other.",
        formatter_class=argparse.ArgumentDefaultsHelpFormatter,
    )
    parser.add_argument("--version", action="version", version=f"romap {__version__}")
    sub = parser.add_subparsers(dest="verb", metavar="VERB", required=True)
    for info in sorted(pkgutil.iter_modules(commands.__path__), key=lambda m: m.name):
        if info.name.startswith("_"):
            continue
        module = importlib.import_module(f"{commands.__name__}.{info.name}")
        module.register(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point; returns the exit status (0 success, 1 bad input, 2 bad usage)."""
    try:
        parser = build_parser()  # imports every verb: Ctrl-C here gets the same one line
    except KeyboardInterrupt:
        print("romap: interrupted", file=sys.stderr)
        return 130
    args = parser.parse_args(argv)
    try:
        return int(args.func(args) or 0)
    except RomapError as err:
        print(f"romap {args.verb}: error: {err}", file=sys.stderr)
        return 1
    except BrokenPipeError:
        # The reader of our output went away (``romap evaluate ... | head``): not an error.
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return 0
    except KeyboardInterrupt:
        print(f"romap {args.verb}: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    raise SystemExit(main())
