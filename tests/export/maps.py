"""A small labelled hallway with a frame, shared by the export tests."""

from __future__ import annotations

import numpy as np

from romap.labels import Label
from romap.segment_map import LEFT, RIGHT, HallwayFrame, SegmentMap

W, D, OT = int(Label.WALL), int(Label.DOOR), int(Label.OTHER)


def small_hallway() -> SegmentMap:
    """A 2 m wide hallway along x: walls at y = +-1, a door on each side, one Other inside."""
    starts = [[0, 1], [2, 1.1], [3, 1], [0, -1], [1.5, -1.05], [2.5, -1], [1, 0.2]]
    ends = [[2, 1], [2.9, 1.1], [6, 1], [1.5, -1], [2.4, -1.05], [6, -1], [1.5, 0.3]]
    seg_map = SegmentMap.from_arrays(
        starts, ends, ids=[f"L0_{i}" for i in range(7)], hallways=[0] * 7,
        sides=[LEFT, LEFT, LEFT, RIGHT, RIGHT, RIGHT, LEFT],
        true_labels=[W, D, W, W, D, W, OT])
    seg_map.labels = seg_map.true_labels.copy()
    seg_map.labels[6] = D
    marg = np.full((7, 3), 0.1)
    marg[np.arange(7), seg_map.labels] = 0.8
    seg_map.marginals = marg
    seg_map.frames = {0: HallwayFrame(origin=(0.0, 0.0), axis=(1.0, 0.0), width=2.0)}
    return seg_map
