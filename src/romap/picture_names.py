"""Picture file names: one rule for every picture romap writes (PNG, SVG or PDF by extension).

Kept free of matplotlib so that a bad ``--plot`` name is refused before any work starts.
"""

from __future__ import annotations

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
