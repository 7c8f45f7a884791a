"""Output folder names for a batch: one per log, distinct even when file names repeat."""

from __future__ import annotations

import re
from pathlib import Path

_LOG_SUFFIXES = (".gz", ".bz2", ".xz", ".log", ".clf", ".carmen", ".bag", ".mcap", ".db3")
_UNSAFE = re.compile(r"[^A-Za-z0-9._+-]+")


def log_stem(log: str | Path) -> str:
    """``robot.carmen.log.gz`` -> ``robot``; a ROS 2 bag folder keeps its name."""
    name = Path(log).name
    while True:
        lowered = name.lower()
        cut = next((s for s in _LOG_SUFFIXES if lowered.endswith(s) and len(name) > len(s)),
                   None)
        if cut is None:
            break
        name = name[: -len(cut)]
    name = _UNSAFE.sub("_", name).strip("._") or "log"
    return name


def folder_names(logs: list[str]) -> list[str]:
    """One folder name per log, in order: the log's stem, with ``-2``, ``-3`` … for repeats.

    The names depend only on the order of ``logs``, so a rerun (``--resume``) finds the same
    folders.
    """
    taken: set[str] = set()
    names = []
    for log in logs:
        stem = log_stem(log)
        name, k = stem, 2
        while name.lower() in taken:
            name, k = f"{stem}-{k}", k + 1
        taken.add(name.lower())
        names.append(name)
    return names
