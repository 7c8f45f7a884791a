"""The ``romap`` command line: one verb per job, each verb a module in :mod:`romap.commands`.

A verb module defines ``register(subparsers)`` which adds its parser and sets ``func`` to a
callable taking the parsed arguments and returning an exit status. Errors meant for the user
(:class:`~romap.errors.RomapError`, missing files) are caught here once and printed as one line.

Startup is kept short: only the module of the verb being run is imported. ``romap --help`` lists
the verbs from :data:`VERBS` without importing any of them; a verb module found in
:mod:`romap.commands` but missing from the table still works (it is imported to register it).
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

#: Verb name -> its one-line help, as its module's ``register`` gives it (a test keeps them equal
#: for every module present; a name without a module in :mod:`romap.commands` is left out).
VERBS: dict[str, str] = {
    "align": "correct a laser log's poses (raw odometry to an aligned map)",
    "batch": "map many logs (local process pool or Dask cluster)",
    "convert": "convert a segment map between formats",
    "demo": "simulate a hallway, map and label it, print accuracy",
    "doors": "list the doors of a labelled map (centre, width, normal)",
    "evaluate": "leave-one-environment-out evaluation (paper Tables 1 and 2)",
    "extract": "extract a segment map with its regions from a laser log",
    "label": "label the segments of a map as Wall/Door/Other",
    "map": "laser log to a labelled map: extract, find regions, label, draw",
    "plot": "draw a segment map, one panel per hallway",
    "simulate": "simulate a labelled hallway and its laser log",
    "stats": "count segments per hallway and label, and summarise segment lengths (metres) per "
             "label",
    "suggest": "print the ids of the segments worth labelling next",
    "train": "fit an RO-Map model on labelled maps",
    "view": "look at a map in the browser and edit its true labels",
}


def verb_modules() -> list[str]:
    """Names of the verb modules in :mod:`romap.commands` (listed, not imported)."""
    return sorted(info.name for info in pkgutil.iter_modules(commands.__path__)
                  if not info.name.startswith("_"))


def chosen_verb(argv: Sequence[str]) -> str | None:
    """The verb on the command line: the first word not starting with ``-`` (the top-level
    parser's own options take no values), or None."""
    return next((word for word in argv if not word.startswith("-")), None)


def register_verb(sub: argparse._SubParsersAction, name: str) -> None:
    """Import the module of verb ``name`` and let it add its parser."""
    importlib.import_module(f"{commands.__name__}.{name}").register(sub)


def build_parser(verb: str | None = None) -> argparse.ArgumentParser:
    """The top-level parser. ``verb`` gets its full parser (its module is imported); every other
    verb in :data:`VERBS` gets a placeholder with its help line, enough for ``romap --help``.
    ``build_parser()`` with no verb imports and registers every verb."""
    parser = argparse.ArgumentParser(
        prog="romap",
        description="Relational object maps: label the line segments of laser maps as "
        "Wall, Door or Other.",
        formatter_class=argparse.ArgumentDefaultsHelpFormatter, allow_abbrev=False,
    )
    parser.add_argument("--version", action="version", version=f"romap {__version__}")
    sub = parser.add_subparsers(dest="verb", metavar="VERB", required=True)
    for name in verb_modules():
        if name not in VERBS or verb is None or name == verb:
            register_verb(sub, name)
        else:
            sub.add_parser(name, help=VERBS[name], add_help=False)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point; returns the exit status (0 success, 1 bad input, 2 bad usage)."""
    argv = list(sys.argv[1:] if argv is None else argv)
    verb = chosen_verb(argv)
    try:
        parser = build_parser(verb if verb in verb_modules() else "")  # Ctrl-C: the same one line
    except KeyboardInterrupt:
        print("romap: interrupted", file=sys.stderr)
        return 130
    args, extra = parser.parse_known_args(argv)
    if extra:  # show the verb's usage, not the top-level one
        getattr(args, "verb_parser", parser).error(f"unrecognized arguments: {' '.join(extra)}")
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
