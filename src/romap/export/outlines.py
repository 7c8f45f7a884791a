"""Outlines of hallways and regions as polygons in metres, for exports and pictures."""

from __future__ import annotations

import numpy as np

from romap.hallways.outline import hallway_outline
from romap.segment_map import SegmentMap


def region_outlines(seg_map: SegmentMap) -> list[tuple[str, int, str, np.ndarray]]:
    """``(name, id, kind, outline)`` for every region, or for every hallway when there are none.

    Regions (``seg_map.region_table``) carry their own outlines; maps without regions (the
    paper's maps, older files) get the hallway rectangles of :func:`hallway_outline`.
    """
    if seg_map.region_table:
        return [(f"region {r.id}", r.id, r.kind, np.asarray(r.outline, dtype=float))
                for _, r in sorted(seg_map.region_table.items()) if len(r.outline) >= 3]
    out = []
    for h in seg_map.hallway_ids:
        outline = hallway_outline(seg_map, h)
        if outline is not None:
            out.append((f"hallway {h}", h, "hallway", outline))
    return out
