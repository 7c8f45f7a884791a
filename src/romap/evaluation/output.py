"""Writing result files with one-line errors instead of tracebacks (a folder, a read-only place).

Wraps :mod:`romap.io.atomic` (whose failures are :class:`~romap.errors.InputError` naming the
file) with checks made before a long run.
"""

from __future__ import annotations

import tempfile
from pathlib import Path

from romap.errors import InputError
from romap.io.atomic import atomic_write_bytes


def check_output_path(path: str | Path, suffixes: tuple[str, ...] | None = None) -> None:
    """Fail early (before a long run) when ``path`` is a folder, has the wrong suffix, or its
    folder can neither be written in nor created (probed in the nearest existing folder with a
    temporary file, so nothing is left behind)."""
    if Path(path).is_dir():
        raise InputError(path, "is a directory, expected a file name to write")
    suffix = Path(path).suffix.lower()
    if suffixes is not None and suffix not in suffixes:
        expected = ", ".join(suffixes)
        raise InputError(path, f"unknown file type {suffix or '(none)'!r}, expected {expected}")
    folder = Path(path).absolute().parent
    while not folder.exists() and folder != folder.parent:
        folder = folder.parent
    if not folder.is_dir():
        raise InputError(path, f"cannot write: {folder} is not a folder")
    try:
        with tempfile.TemporaryFile(dir=folder):
            pass
    except OSError as err:
        raise InputError(path, f"cannot write in {folder}: {err.strerror or err}") from None


def write_result_bytes(path: str | Path, data: bytes) -> None:
    """Atomically write ``data``; ``InputError`` when the file cannot be written."""
    if Path(path).is_dir():
        raise InputError(path, "is a directory, expected a file name to write")
    atomic_write_bytes(path, data)  # file-system failures come back as InputError


def write_result_text(path: str | Path, text: str) -> None:
    """UTF-8 text version of :func:`write_result_bytes`."""
    write_result_bytes(path, text.encode("utf-8"))
