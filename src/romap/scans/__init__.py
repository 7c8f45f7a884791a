"""Laser scans to segment maps: per-scan line extraction and fusion across scans."""

from __future__ import annotations

from typing import TYPE_CHECKING

from romap._lazy import lazy_exports

if TYPE_CHECKING:
    from romap.scans.extract import ExtractParams, ScanLines, extract_lines, extract_scan
    from romap.scans.fusion import FusionParams, fuse_groups, fuse_lines

#: Public names and their modules, imported on first use (see :mod:`romap._lazy`).
_EXPORTS = {
    "ExtractParams": "romap.scans.extract",
    "FusionParams": "romap.scans.fusion",
    "ScanLines": "romap.scans.extract",
    "extract_lines": "romap.scans.extract",
    "extract_scan": "romap.scans.extract",
    "fuse_groups": "romap.scans.fusion",
    "fuse_lines": "romap.scans.fusion",
}
__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)

__all__ = ["ExtractParams", "FusionParams", "ScanLines", "extract_lines", "extract_scan",
           "fuse_groups", "fuse_lines"]
