"""Saving figures as PNG, SVG or PDF, atomically (rendered in memory, then temp file + rename)."""

from __future__ import annotations

import io
from pathlib import Path
from typing import TYPE_CHECKING

from romap.io.atomic import atomic_write_bytes
from romap.picture_names import picture_format, picture_metadata, silence_intended_matplotlib_notes

if TYPE_CHECKING:
    from matplotlib.figure import Figure

#: Resolution of PNG files (dots per inch).
PNG_DPI = 150

silence_intended_matplotlib_notes()


def save_figure(fig: Figure, path: str | Path, *, dpi: int = PNG_DPI) -> None:
    """Write ``fig`` to ``path`` (PNG, SVG or PDF by extension) so no half-written file is left.

    SVG and PDF output are deterministic (fixed hash salt, no dates) so equal figures give equal
    files.
    """
    import matplotlib as mpl  # noqa: PLC0415  (slow to import; only when drawing)

    kind = picture_format(path)
    buffer = io.BytesIO()
    metadata = picture_metadata(kind)
    with mpl.rc_context({"svg.hashsalt": "romap", "svg.fonttype": "none"}):
        fig.savefig(buffer, format=kind, dpi=dpi, metadata=metadata, facecolor="white")
    atomic_write_bytes(path, buffer.getvalue())
