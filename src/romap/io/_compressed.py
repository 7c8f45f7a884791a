"""Line-by-line reading of plain, gzip, bzip2 or xz files (told apart by their magic bytes)."""

from __future__ import annotations

import bz2
import gzip
import lzma
import sys
import zlib
from collections import Counter
from collections.abc import Iterable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import BinaryIO

from tqdm import tqdm

from romap.errors import InputError
from romap.io.atomic import open_for_reading
from romap.limits import MAX_LINE_CHARS

_PROGRESS_EVERY = 4096  # lines between progress-bar updates
_COMPRESSED = ((b"\x1f\x8b", gzip.open), (b"BZh", bz2.open), (b"\xfd7zXZ", lzma.open))
_STREAM_ERRORS = (OSError, EOFError, zlib.error, lzma.LZMAError, ValueError)


@contextmanager
def _open_stream(path: Path) -> Iterator[tuple[BinaryIO, Iterable[bytes]]]:
    """``(raw file, decompressed stream)``; compression detected from the magic bytes."""
    with open_for_reading(path) as raw:
        magic = raw.read(6)
        raw.seek(0)
        for prefix, opener in _COMPRESSED:
            if magic.startswith(prefix):
                with opener(raw, "rb") as stream:
                    yield raw, stream
                return
        yield raw, raw


def _skip_long_line(path: Path, stream: BinaryIO, number: int, lenient: bool,
                    skipped: Counter[str] | None) -> None:
    """Refuse line ``number`` (longer than :data:`MAX_LINE_CHARS`), or with ``lenient`` read
    past its end in bounded pieces and count it as ``<line too long>``."""
    if not lenient:
        msg = f"line longer than {MAX_LINE_CHARS} characters (romap's limit)"
        raise InputError(path, msg, number)
    while True:
        piece = stream.readline(MAX_LINE_CHARS)
        if not piece or piece.endswith(b"\n"):
            break
    if skipped is not None:
        skipped["<line too long>"] += 1


def log_lines(path: Path, *, progress: bool = False, lenient: bool = False,
              skipped: Counter[str] | None = None) -> Iterator[bytes]:
    """The lines of a possibly compressed file, with an optional progress bar (stderr) over
    its bytes. A corrupt compressed stream raises InputError, or with ``lenient`` ends the
    lines and counts ``<corrupt end of file>`` in ``skipped``."""
    with _open_stream(path) as (raw, stream):
        bar = None
        if progress:
            bar = tqdm(total=path.stat().st_size, unit="B", unit_scale=True, file=sys.stderr,
                       desc=path.name, leave=False)
        try:
            count = 0
            while True:
                try:
                    line = stream.readline(MAX_LINE_CHARS + 1)
                    if not line:
                        break
                    if len(line) > MAX_LINE_CHARS and not line.endswith(b"\n"):
                        _skip_long_line(path, stream, count + 1, lenient, skipped)
                        count += 1
                        continue
                except _STREAM_ERRORS as err:
                    if not lenient:
                        msg = f"corrupt or truncated compressed data after line {count}: {err}"
                        raise InputError(path, msg) from err
                    if skipped is not None:
                        skipped["<corrupt end of file>"] += 1
                    break
                count += 1
                if bar is not None and count % _PROGRESS_EVERY == 0:
                    bar.update(raw.tell() - bar.n)
                yield line
        finally:
            if bar is not None:
                bar.close()
