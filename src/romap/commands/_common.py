"""Flags shared by every verb, so that ``--seed``, ``--out``, ``--plot``, ``--jobs`` mean the same
everywhere."""

from __future__ import annotations

import argparse


def add_verb(subparsers: argparse._SubParsersAction, name: str, help_text: str,
             description: str | None = None) -> argparse.ArgumentParser:
    """Add a verb parser that shows defaults in its help."""
    return subparsers.add_parser(
        name, help=help_text, description=description or help_text,
        formatter_class=argparse.ArgumentDefaultsHelpFormatter,
    )


def add_seed(parser: argparse.ArgumentParser, default: int = 0) -> None:
    parser.add_argument("--seed", type=int, default=default,
                        help="random seed; the same seed gives the same result")


def add_out(parser: argparse.ArgumentParser, help_text: str, *, required: bool = True) -> None:
    parser.add_argument("--out", "-o", required=required, default=None, help=help_text)


def add_plot(parser: argparse.ArgumentParser,
             help_text: str = "also write a picture to this file (.png, .svg or .pdf)") -> None:
    parser.add_argument("--plot", "-p", default=None, metavar="FILE", help=help_text)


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
