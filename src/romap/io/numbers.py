"""Strict, linear-time parsing of numbers written as text (the ``.map`` and CSV formats).

Python's ``float`` and ``int`` accept more than a data file should (``1_0`` is 10, `` 1`` and
``infinity`` pass) and ``int`` refuses more than 4,300 digits with an exception of its own.
These parsers accept plain decimal notation only, refuse a token longer than
:data:`romap.limits.MAX_NUMBER_CHARS` before any regular expression sees it, and return None
for anything else so that the caller can name the file and line.
"""

from __future__ import annotations

import re

from romap.limits import MAX_NUMBER_CHARS

# ASCII digits only: ``\d`` would also match other scripts' digits, which ``float`` accepts.
_FLOAT = re.compile(r"[-+]?(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][-+]?[0-9]+)?"
                    r"|[-+]?(?:nan|inf|infinity)", re.IGNORECASE)
_INT = re.compile(r"[-+]?[0-9]+")


def parse_decimal(text: str) -> float | None:
    """The value of a decimal number such as ``-1.5e3`` (also ``nan`` and ``inf``, which the
    callers refuse with their own message); None for anything else or a too long token."""
    if len(text) > MAX_NUMBER_CHARS or _FLOAT.fullmatch(text) is None:
        return None
    return float(text)


def parse_integer(text: str) -> int | None:
    """The value of a decimal integer of at most :data:`MAX_NUMBER_CHARS` characters, or None."""
    if len(text) > MAX_NUMBER_CHARS or _INT.fullmatch(text) is None:
        return None
    return int(text)
