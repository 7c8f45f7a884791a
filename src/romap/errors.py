"""Error types: every user-facing failure is a :class:`RomapError` with a one-line message."""

from __future__ import annotations

from pathlib import Path


class RomapError(Exception):
    """Base class of all errors romap raises on purpose (bad input, bad arguments)."""


class InputError(RomapError):
    """Bad input data, located by file and (where it applies) line number.

    The message reads ``FILE:LINE: reason`` (or ``FILE: reason``) on one line; a file name
    with a newline or other control character is shown quoted (``'a\\nb.map':3: ...``).
    """

    def __init__(self, path: str | Path | None, reason: str, line: int | None = None) -> None:
        self.path = None if path is None else str(path)
        self.line = line
        self.reason = str(reason).replace("\r", " ").replace("\n", " ")
        where = self.path if self.path is not None else "<input>"
        if not where.isprintable():  # a newline or escape in a file name: one line still
            where = repr(where)
        if line is not None:
            where = f"{where}:{line}"
        super().__init__(f"{where}: {self.reason}")
