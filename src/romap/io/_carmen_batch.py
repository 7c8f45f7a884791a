"""Vectorised parsing of the common CARMEN lines (``FLASER``/``RLASER`` and ``ODOM``) in chunks.

ROBOTLASER lines stay with the per-line parser: chunking them (a full split per line to find
the remission count) was measured slower than the per-line parse (4.45 s against 4.09 s on the
raw csail log), so it was not kept.

The reader hands every such line to a :class:`LineBatches`; a chunk of lines of one message
type is parsed at once: the numbers of all its lines are joined into one text and read by one
``numpy.fromstring`` call (C, no Python object per number). The fast path takes a chunk only
when every line is in the plain shape the shared logs have (single spaces, plain decimal
numbers of the characters ``0-9 + - . e E``, the field count of the layout, finite poses); the
values are bit for bit those of Python's ``float``. Any other
chunk is parsed line by line by the strict parsers of :mod:`romap.io._carmen_messages`, so
errors (file, line number and field of the first bad line) and lenient skipping are exactly
those of the per-line reader.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from romap.errors import InputError
from romap.io._carmen_messages import (
    MAX_BEAMS,
    LaserRecord,
    MalformedLineError,
    old_laser_geometry,
)
from romap.limits import MAX_NUMBER_CHARS

#: Lines per chunk: bounds the text held before parsing (a few MB for 361-beam scans).
CHUNK_LINES = 2048
#: Messages parsed in chunks: name -> numbers after the name up to the ipc timestamp, given
#: the first field (FLASER: ``n``, the ranges, 6 pose fields, the timestamp).
_OLD = {b"FLASER", b"RLASER"}
BATCHED = _OLD | {b"ODOM"}
_NUMERIC = b"0123456789+-.eE "
#: Whitespace other than single spaces, on which str.split() and a split at b" " disagree.
_ODD_WHITESPACE = b"\t\r\x0b\x0c\x1c\x1d\x1e\x1f"
_TRAILER = 2  # optional ``host logger_timestamp`` after the ipc timestamp


@dataclass
class LineBatches:
    """Pending FLASER/RLASER/ODOM lines and what their parse produced.

    ``slow(name, tokens, number)`` handles one line the per-line way (it appends to
    ``records``/``odometry`` or raises/counts exactly as the reader does for other lines).
    """

    slow: Callable[[str, list[str], int], None]
    records: dict[str, list[LaserRecord]]
    odometry: list[tuple[float, float, float, float]]
    pending: dict[bytes, list[tuple[int, bytes]]] = field(default_factory=dict)

    def add(self, name: bytes, number: int, line: bytes) -> None:
        """Queue line ``number`` (its bytes, message ``name``); parse the chunk when full."""
        queue = self.pending.setdefault(name, [])
        queue.append((number, line))
        if len(queue) >= CHUNK_LINES:
            self.flush(name)

    def flush_all(self) -> None:
        """Parse every pending chunk; of several bad lines, the first in the file is raised."""
        first_error: InputError | None = None
        for name in list(self.pending):
            try:
                self.flush(name)
            except InputError as err:
                if first_error is None or (err.line or 0) < (first_error.line or 0):
                    first_error = err
        if first_error is not None:
            raise first_error

    def flush(self, name: bytes) -> None:
        """Parse the pending lines of ``name``: fast when they are plain, else line by line."""
        lines = self.pending.pop(name, [])
        if not lines:
            return
        if not _fast(name, lines, self.records, self.odometry):
            text = name.decode()
            for number, line in lines:
                self.slow(text, line.decode("ascii", "replace").split(), number)


def _fast(name: bytes, lines: list[tuple[int, bytes]],
          records: dict[str, list[LaserRecord]],
          odometry: list[tuple[float, float, float, float]]) -> bool:
    """Parse ``lines`` at once and append their results; False (nothing appended) when a line
    is not in the plain shape, so that the caller parses them one by one."""
    old = name in _OLD
    bodies = [line.rstrip(b"\n") for _, line in lines]
    chunk = b"\n" + b"\n".join(bodies) + b"\n"
    if (len(chunk.translate(None, _ODD_WHITESPACE)) != len(chunk) or b"  " in chunk
            or b"\n " in chunk or b" \n" in chunk or b"\n\n" in chunk):
        return False
    parts, beams = [], []
    for body in bodies:  # fields are single-space separated (checked above)
        head = body.split(b" ", 2)
        if old:
            n_text = head[1] if len(head) > 1 else b""
            if not n_text.isdigit() or not 1 <= (n := int(n_text)) <= MAX_BEAMS:
                return False
            need = n + 8  # n, the ranges, 6 pose fields and the timestamp
        else:
            n, need = 0, 7
        extra = body.count(b" ") - need  # fields after the name, beyond the layout's
        if not 0 <= extra <= _TRAILER:
            return False
        numbers = body[len(head[0]) + 1:]
        if extra:
            numbers = numbers.rsplit(b" ", extra)[0]
        if max(map(len, numbers.rsplit(b" ", 7)[-7:])) > MAX_NUMBER_CHARS:  # parse_decimal
            return False
        parts.append(numbers)
        beams.append(n)
    text = b" ".join(parts)
    if text.translate(None, _NUMERIC):
        return False
    try:
        values = np.fromstring(text, sep=" ")  # C strtod, correctly rounded as float()
    except ValueError:  # a token strtod cannot read whole
        return False
    counts = np.asarray(beams, dtype=np.int64) + (8 if old else 7)
    if len(values) != int(counts.sum()):
        return False
    starts = np.concatenate([[0], np.cumsum(counts)[:-1]])
    tails = starts + counts - 7  # the 7 numbers after the ranges (or the whole ODOM line)
    tail = values[tails[:, None] + np.arange(7)]
    if not np.isfinite(tail).all():
        return False
    if old:
        out = records.setdefault(name.decode(), [])
        text_name = name.decode()
        for k, n in enumerate(beams):
            start, step = old_laser_geometry(n)
            x, y, th, ox, oy, oth, t = tail[k].tolist()
            out.append(LaserRecord(text_name, t, values[starts[k] + 1:starts[k] + 1 + n], start,
                                   step, np.nan, (x, y, th), (ox, oy, oth)))
    else:
        odometry.extend((t, x, y, th) for x, y, th, _tv, _rv, _acc, t in tail.tolist())
    return True


__all__ = ["BATCHED", "CHUNK_LINES", "LineBatches", "MalformedLineError"]
