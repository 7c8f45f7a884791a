"""Picture file names: one rule for every picture romap writes (PNG, SVG or PDF by extension).

Kept free of matplotlib so that a bad ``--plot`` name is refused before any work starts.
"""

from __future__ import annotations

import logging
from pathlib import Path

from romap.errors import InputError

#: Picture formats by file extension (lower case).
PICTURE_FORMATS = {".png": "png", ".svg": "svg", ".pdf": "pdf"}
PICTURE_CHOICES = ", ".join(PICTURE_FORMATS)


def picture_format(path: str | Path) -> str:
    """``"png"``, ``"svg"`` or ``"pdf"`` from the extension of ``path``; InputError otherwise."""
    suffix = Path(path).suffix.lower()
    if suffix not in PICTURE_FORMATS:
        what = f"unknown picture extension {suffix!r}" if suffix else "no picture extension"
        raise InputError(path, f"{what}, expected one of {PICTURE_CHOICES}")
    return PICTURE_FORMATS[suffix]


def picture_metadata(kind: str) -> dict[str, str | None]:
    """Metadata that keeps the bytes of a picture the same from run to run (no dates)."""
    if kind == "svg":
        return {"Date": None}
    if kind == "pdf":
        return {"CreationDate": None, "Creator": "romap"}
    return {"Software": "romap"}


class _IntendedAspect(logging.Filter):
    """Drops matplotlib's note that equal aspect overrides the y limits: romap's panels ask for
    exactly that (fixed x range, equal scale), so the note on every large map is noise."""

    def filter(self, record: logging.LogRecord) -> bool:
        return not record.getMessage().startswith("Ignoring fixed y limits to fulfill fixed "
                                                  "data aspect")


def silence_intended_matplotlib_notes() -> None:
    """Install :class:`_IntendedAspect` once on matplotlib's axes logger."""
    logger = logging.getLogger("matplotlib.axes._base")
    if not any(isinstance(f, _IntendedAspect) for f in logger.filters):
        logger.addFilter(_IntendedAspect())
