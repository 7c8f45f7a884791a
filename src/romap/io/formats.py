"""Read and write segment maps in any supported format, chosen by the file extension."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from pathlib import Path

from romap.errors import InputError
from romap.io.csv_format import read_csv_map, write_csv_map
from romap.io.json_doorways import DoorwayLike
from romap.io.json_format import read_json_map, write_json_map
from romap.io.paper_format import PAPER_UNIT_METRES, read_paper_map, write_paper_map
from romap.segment_map import SegmentMap

#: Supported map file extensions and what they hold.
MAP_FORMATS = {
    ".map": "the paper's labelled segment text format",
    ".json": "romap JSON map document, version 3",
    ".csv": "CSV table, one row per segment",
}


def map_format(path: str | Path) -> str:
    """The extension (``.map``, ``.json`` or ``.csv``) of ``path``, lower-cased; InputError else.

    A directory is an InputError too, whatever its name (checked first: its "extension" means
    nothing).
    """
    if Path(path).is_dir():
        raise InputError(path, "is a directory, expected a map file (.map, .json or .csv)")
    suffix = Path(path).suffix.lower()
    if suffix not in MAP_FORMATS:
        shown = repr(suffix) if suffix else "no extension"
        msg = f"unknown map file extension {shown}, expected one of {', '.join(MAP_FORMATS)}"
        raise InputError(path, msg)
    return suffix


def read_map(path: str | Path, *, scale: float = PAPER_UNIT_METRES) -> SegmentMap:
    """Read a map from ``path``; ``scale`` (metres per unit) applies to ``.map`` files only."""
    kind = map_format(path)
    if kind == ".map":
        return read_paper_map(path, scale)
    readers: dict[str, Callable[[str | Path], SegmentMap]] = {
        ".json": read_json_map, ".csv": read_csv_map}
    return readers[kind](path)


def write_map(seg_map: SegmentMap, path: str | Path, *, scale: float = PAPER_UNIT_METRES,
              use_predicted: bool = False, misalignment_score: float | None = None,
              doorways: Sequence[DoorwayLike] = ()) -> None:
    """Write ``seg_map`` to ``path`` atomically, in the format named by its extension.

    ``scale`` (metres per unit) and ``use_predicted`` (write predicted instead of true labels)
    apply to ``.map`` files only, which hold a single label column and no marginals;
    ``misalignment_score`` and ``doorways`` (region finding's) to JSON only.
    """
    kind = map_format(path)
    if kind == ".map":
        write_paper_map(seg_map, path, scale, use_predicted=use_predicted)
    elif kind == ".json":
        write_json_map(seg_map, path, misalignment_score=misalignment_score, doorways=doorways)
    else:
        write_csv_map(seg_map, path)
