"""Flags shared by every verb, so that ``--seed``, ``--out``, ``--plot``, ``--jobs``, ``--quiet``
mean the same everywhere, and the parser rules every verb follows (no abbreviated flags, a usage
error shows the verb's own usage, help shows defaults only where they say something)."""

from __future__ import annotations

import argparse
import sys

from romap.errors import RomapError
from romap.limits import MAX_SEED, check_sampler_sizes
from romap.picture_names import PICTURE_CHOICES, picture_format


class HelpFormatter(argparse.ArgumentDefaultsHelpFormatter):
    """Shows ``(default: ...)`` except for required options and defaults of None or False
    (whose help text says what leaving them out does)."""

    def _get_help_string(self, action: argparse.Action) -> str | None:
        if action.required or action.default is None or action.default is False \
                or not action.option_strings:
            return action.help
        return super()._get_help_string(action)


def add_verb(subparsers: argparse._SubParsersAction, name: str, help_text: str,
             description: str | None = None) -> argparse.ArgumentParser:
    """Add a verb parser: defaults in its help, abbreviated flags refused, and the parser kept
    in the parsed arguments (``verb_parser``) so that late usage errors show its usage."""
    parser = subparsers.add_parser(name, help=help_text, description=description or help_text,
                                   formatter_class=HelpFormatter, allow_abbrev=False)
    parser.set_defaults(verb_parser=parser)
    return parser


def seed_value(text: str) -> int:
    """argparse type of ``--seed``: an integer in 0..2**32-1, the same rule on every verb."""
    try:
        value = int(text)
    except ValueError:
        msg = f"expected an integer in 0..{MAX_SEED}, got {text!r}"
        raise argparse.ArgumentTypeError(msg) from None
    if not 0 <= value <= MAX_SEED:
        msg = f"expected an integer in 0..{MAX_SEED}, got {value}"
        raise argparse.ArgumentTypeError(msg)
    return value


def add_seed(parser: argparse.ArgumentParser, default: int = 0) -> None:
    parser.add_argument("--seed", type=seed_value, default=default,
                        help=f"random seed in 0..{MAX_SEED}; the same seed gives the same result")


def add_out(parser: argparse.ArgumentParser, help_text: str, *, required: bool = True) -> None:
    parser.add_argument("--out", "-o", required=required, default=None, help=help_text)


def add_plot(parser: argparse.ArgumentParser,
             help_text: str = "also write a picture of the labelled map to FILE") -> None:
    parser.add_argument("--plot", "-p", default=None, metavar="FILE",
                        help=f"{help_text} ({PICTURE_CHOICES} by extension)")


def add_quiet(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--quiet", "-q", action="store_true",
                        help="no progress bars or summaries (notes and errors still print)")


def add_force(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--force", action="store_true",
                        help="replace files in --out that romap did not write there")


def add_points(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--points", action="store_true",
                        help="draw the laser points (up to 200,000, a random subset beyond) "
                        "behind the segments of the overview picture")


def add_jobs(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--jobs", "-j", type=int, default=1,
                        help="parallel worker processes (results do not depend on it)")


def add_scale(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--scale", type=float, default=10.0,
                        help="metres per unit of the paper's .map files (estimated from door "
                        "widths)")


def check_picture(path: str | None) -> None:
    """Refuse a picture name romap cannot write before any work starts (None: no picture)."""
    if path is not None:
        picture_format(path)


def check_sampler_flags(n_chains: int, n_sweeps: int, burn_in: int) -> None:
    """Refuse ``--chains``/``--sweeps``/``--burn-in`` out of range, as model files are."""
    problem = check_sampler_sizes(n_chains, n_sweeps, burn_in)
    if problem is not None:
        msg = f"--{problem}"
        raise RomapError(msg)


def note(args: argparse.Namespace, verb: str, text: str) -> None:
    """Print ``romap VERB: note: TEXT`` on stderr (also under ``--quiet``: a note says something
    about the result the user must know)."""
    del args
    print(f"romap {verb}: note: {text}", file=sys.stderr)


def say(args: argparse.Namespace, text: str) -> None:
    """Print a summary line on stdout unless ``--quiet``."""
    if not getattr(args, "quiet", False):
        print(text)
