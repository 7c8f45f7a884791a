"""Saving figures as PNG, SVG or PDF, atomically (rendered in memory, then temp file + rename)."""

from __future__ import annotations

import io
from pathlib import Path
from typing import TYPE_CHECKING

from romap.errors import InputError
from romap.io.atomic import atomic_write_bytes

if TYPE_CHECKING:
    from matplotlib.figure import Figure

#: Picture formats by extension.
PICTURE_FORMATS = {".png": "png", ".svg": "svg", ".pdf": "pdf"}
#: Resolution of PNG files (dots per inch).
PNG_DPI = 150


def picture_format(path: str | Path) -> str:
    """``"png"``, ``"svg"`` or ``"pdf"`` from the extension of ``path``; InputError otherwise."""
    suffix = Path(path).suffix.lower()
    if suffix not in PICTURE_FORMATS:
        shown = f"unknown picture extension {suffix!r}" if suffix else "no picture extension"
        msg = f"{shown}, expected one of {', '.join(PICTURE_FORMATS)}"
        raise InputError(path, msg)
    return PICTURE_FORMATS[suffix]


def save_figure(fig: Figure, path: str | Path, *, dpi: int = PNG_DPI) -> None:
    """Write ``fig`` to ``path`` (PNG, SVG or PDF by extension); no half-written file is left.

    SVG and PDF output are deterministic (fixed hash salt, no dates) so equal figures give equal
    files.
    """
    import matplotlib as mpl  # noqa: PLC0415  (slow to import; only when drawing)

    kind = picture_format(path)
    buffer = io.BytesIO()
    metadata = {"svg": {"Date": None}, "pdf": {"CreationDate": None, "ModDate": None}}.get(
        kind, {"Software": "romap"})
    with mpl.rc_context({"svg.hashsalt": "romap", "svg.fonttype": "none"}):
        fig.savefig(buffer, format=kind, dpi=dpi, metadata=metadata, facecolor="white")
    atomic_write_bytes(path, buffer.getvalue())
