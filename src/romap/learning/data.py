"""Labelled training maps from files and folders (``romap train MAP_OR_DIR...``)."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np

from romap.errors import InputError
from romap.io.paper_format import PAPER_UNIT_METRES, read_paper_map
from romap.segment_map import SegmentMap

#: File suffixes picked up from a folder.
MAP_SUFFIXES = (".map", ".json")


def read_labelled_map(path: Path, scale: float = PAPER_UNIT_METRES, *,
                      partial: bool = False) -> SegmentMap:
    """One map file; every segment must have a true label (some, with ``partial``).

    ``.map`` is the paper's format; other formats go through ``romap.io.formats.read_map`` when
    that module exists.
    """
    if path.suffix.lower() == ".map":
        seg_map = read_paper_map(path, scale)
    else:
        try:
            from romap.io.formats import read_map  # noqa: PLC0415 - optional reader module
        except ImportError:
            raise InputError(path, "only .map files can be read by this romap build") from None
        seg_map = read_map(path, scale=scale)
    missing = int(np.sum(seg_map.true_labels < 0))
    if partial and missing == len(seg_map):
        raise InputError(path, f"all {missing} segments have no true label; training needs "
                         "some labelled segments")
    if missing and not partial:
        raise InputError(path, f"{missing} of {len(seg_map)} segments have no true label; "
                         "training needs labelled maps")
    return seg_map


def expand_paths(paths: Sequence[str | Path]) -> list[Path]:
    """Files as given, folders replaced by their map files (sorted); error when none found."""
    out: list[Path] = []
    for raw in paths:
        path = Path(raw)
        if path.is_dir():
            found = sorted(p for p in path.iterdir() if p.suffix.lower() in MAP_SUFFIXES
                           and p.is_file())
            if not found:
                raise InputError(path, "folder holds no .map or .json map files")
            out.extend(found)
        elif path.is_file():
            out.append(path)
        else:
            raise InputError(path, "no such file or directory")
    return out


def check_distinct(files: Sequence[Path]) -> None:
    """Refuse a file given twice, or two files of one folder with the same name stem (``a.map``
    and ``a.json``: the same environment in two formats would be trained on twice)."""
    seen: dict[tuple[Path, str], Path] = {}
    for path in files:
        key = (path.resolve().parent, path.stem.lower())
        if key in seen:
            first = seen[key]
            reason = ("given twice" if first.resolve() == path.resolve() else
                      f"same environment as {first} (same name); give only one of them")
            raise InputError(path, reason)
        seen[key] = path


def load_training_maps(paths: Sequence[str | Path], scale: float = PAPER_UNIT_METRES, *,
                       partial: bool = False) -> tuple[list[SegmentMap], list[Path]]:
    """The hallways of every labelled map under ``paths``, and the files they came from.

    With ``partial``, maps where only some segments have a true label are accepted.

    A file given twice, or two files of one folder with the same stem, are refused
    (:func:`check_distinct`).
    """
    files = expand_paths(paths)
    check_distinct(files)
    hallways: list[SegmentMap] = []
    for path in files:
        hallways.extend(read_labelled_map(path, scale, partial=partial).split_hallways())
    return hallways, files
