"""Exports for the tools robotics people already use: GeoJSON, Foxglove scenes, door lists.

Each writer takes a labelled :class:`~romap.segment_map.SegmentMap` and writes one file
atomically; :func:`export_map` picks the writer by extension.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

from romap.errors import InputError
from romap.segment_map import SegmentMap

#: Export file extensions and what they hold.
EXPORT_FORMATS = {
    ".geojson": "GeoJSON FeatureCollection: one LineString per segment, hallway/region Polygons",
    ".mcap": "Foxglove scene (foxglove.SceneUpdate) in an MCAP file (needs romap[foxglove])",
}


def is_export(path: str | Path) -> bool:
    """True when ``path`` names an export format (write-only) rather than a map format."""
    return Path(path).suffix.lower() in EXPORT_FORMATS


def export_map(seg_map: SegmentMap, path: str | Path) -> None:
    """Write ``seg_map`` to ``path`` in the export format its extension names."""
    suffix = Path(path).suffix.lower()
    if Path(path).is_dir():
        raise InputError(path, "is a directory, expected a file to write")
    writers: dict[str, Callable[[SegmentMap, str | Path], None]]
    if suffix == ".geojson":
        from romap.export.geojson import write_geojson  # noqa: PLC0415

        writers = {suffix: write_geojson}
    elif suffix == ".mcap":
        from romap.export.foxglove_scene import write_foxglove_scene  # noqa: PLC0415

        writers = {suffix: write_foxglove_scene}
    else:
        shown = repr(suffix) if suffix else "no extension"
        raise InputError(path, f"unknown export extension {shown}, expected one of "
                         f"{', '.join(EXPORT_FORMATS)}")
    writers[suffix](seg_map, path)
