"""Laser scans to segment maps: per-scan line extraction and fusion across scans."""

from romap.scans.extract import ExtractParams, ScanLines, extract_lines, extract_scan
from romap.scans.fusion import FusionParams, fuse_groups, fuse_lines

__all__ = ["ExtractParams", "FusionParams", "ScanLines", "extract_lines", "extract_scan",
           "fuse_groups", "fuse_lines"]
