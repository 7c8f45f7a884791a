"""File helpers: atomic writes (temporary file + rename) and text reads with clean errors."""

from __future__ import annotations

import glob
import os
import tempfile
from pathlib import Path
from typing import BinaryIO

from romap.errors import InputError


def atomic_write_bytes(path: str | Path, data: bytes) -> None:
    """Write ``data`` to ``path`` so that readers see either the old file or the whole new one.

    Failures of the file system (no permission, no space, a directory in the way) raise
    :class:`InputError` naming the path; no temporary file is left behind.
    """
    target = Path(path)
    try:
        target.parent.mkdir(parents=True, exist_ok=True)
        _remove_stale_temporaries(target)
        fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.romap-{os.getpid()}-", suffix=".tmp",
                                   dir=target.parent)
    except OSError as err:
        raise InputError(path, f"cannot write: {err.strerror or err}") from err
    try:
        os.fchmod(fd, _file_mode(target))
        with os.fdopen(fd, "wb") as handle:
            handle.write(data)
            handle.flush()
            os.fsync(handle.fileno())
        Path(tmp).replace(target)
    except OSError as err:
        Path(tmp).unlink(missing_ok=True)
        raise InputError(path, f"cannot write: {err.strerror or err}") from err
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def temporary_owner(name: str) -> int | None:
    """The process id in the name of a temporary file of :func:`atomic_write_bytes`
    (``.NAME.romap-PID-XXXX.tmp``), or None for any other name."""
    if not (name.startswith(".") and name.endswith(".tmp")):
        return None
    _, marker, rest = name.rpartition(".romap-")
    pid = rest.split("-", 1)[0]
    return int(pid) if marker and pid.isdigit() and len(pid) < 10 else None


def _remove_stale_temporaries(target: Path) -> None:
    """Remove temporary files for ``target`` left by writers that were killed."""
    for entry in target.parent.glob(f".{glob.escape(target.name)}.romap-*.tmp"):
        pid = temporary_owner(entry.name)
        if pid is not None and pid != os.getpid() and not process_alive(pid):
            entry.unlink(missing_ok=True)


def process_alive(pid: int) -> bool:
    """Whether a process with this id runs (on this machine)."""
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def _file_mode(target: Path) -> int:
    """Permissions for the new file: the old file's, or what ``open`` would give (umask)."""
    try:
        return target.stat().st_mode & 0o7777
    except OSError:
        umask = os.umask(0o022)
        os.umask(umask)
        return 0o666 & ~umask


def atomic_write_text(path: str | Path, text: str) -> None:
    """UTF-8 text version of :func:`atomic_write_bytes`."""
    atomic_write_bytes(path, text.encode("utf-8"))


def open_for_reading(path: str | Path) -> BinaryIO:
    """Open a file in binary mode, turning OS errors into one-line :class:`InputError`."""
    try:
        return Path(path).open("rb")
    except FileNotFoundError:
        raise InputError(path, "no such file") from None
    except IsADirectoryError:
        raise InputError(path, "is a directory, expected a file") from None
    except OSError as err:
        raise InputError(path, f"cannot read: {err.strerror}") from err


def read_text(path: str | Path) -> str:
    """Read a UTF-8 text file, turning OS and decoding errors into :class:`InputError`.

    A leading byte-order mark (as Excel and Notepad write) is dropped.
    """
    with open_for_reading(path) as handle:
        try:
            data = handle.read()
        except OSError as err:
            raise InputError(path, f"cannot read: {err.strerror}") from err
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as err:
        line = data[: err.start].count(b"\n") + 1
        raise InputError(path, "not UTF-8 text", line) from None
