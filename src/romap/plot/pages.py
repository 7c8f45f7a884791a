"""Pictures of large maps stay bounded: at most :data:`HALLWAYS_PER_PAGE` hallways a picture.

A map of 1,250 hallways drew one 2250 x 461,059 px PNG (5.7 GB to render). :func:`page_maps`
splits a map into pages of whole hallways (the segments in no hallway go on the first page), and
:func:`page_path` names page ``k`` beside the first: ``map.png``, ``map.p2.png``, ...
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from romap.segment_map import NO_HALLWAY, SegmentMap

#: Hallways drawn in one picture (two rows each with truth and prediction).
HALLWAYS_PER_PAGE = 8


def page_maps(seg_map: SegmentMap, per_page: int = HALLWAYS_PER_PAGE) -> list[SegmentMap]:
    """The map split into pages of at most ``per_page`` hallways (one page when it fits)."""
    ids = list(seg_map.hallway_ids)
    if len(ids) <= per_page:
        return [seg_map]
    pages = []
    for k in range(0, len(ids), per_page):
        keep = np.isin(seg_map.hallways, ids[k:k + per_page])
        if k == 0:
            keep |= seg_map.hallways == NO_HALLWAY
        pages.append(seg_map.subset(np.flatnonzero(keep)))
    return pages


def page_path(path: str | Path, page: int) -> Path:
    """File of page ``page`` (1-based): ``path`` itself for page 1, else ``STEM.pK.EXT``."""
    path = Path(path)
    return path if page == 1 else path.with_name(f"{path.stem}.p{page}{path.suffix}")
