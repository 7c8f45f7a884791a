"""Random but complete segment maps for round-trip tests (every optional field filled)."""

from __future__ import annotations

import numpy as np

from romap.hallways.frames import assign_hallway_frames
from romap.labels import UNLABELLED
from romap.segment_map import NO_HALLWAY, SegmentMap


def random_map(seed: int, n: int = 20, *, optional: bool = True,
               all_in_hallways: bool = False) -> SegmentMap:
    """``n`` random segments in up to 3 hallways (some in none), labels partly missing.

    With ``optional`` the marginals, support and scan support are filled in too; with
    ``all_in_hallways`` the segments of no hallway go to hallway 0 (as ``.map`` files need).
    """
    rng = np.random.default_rng(seed)
    starts = rng.normal(scale=rng.choice([1e-3, 1.0, 1e4]), size=(n, 2))
    ends = starts + rng.normal(size=(n, 2))
    hallways = rng.integers(NO_HALLWAY, 3, size=n)
    if all_in_hallways:
        hallways[hallways == NO_HALLWAY] = 0
    true_labels = rng.integers(UNLABELLED, 3, size=n)
    seg_map = SegmentMap.from_arrays(starts, ends, ids=[f"s{i}-{rng.integers(1000)}" for i in
                                                        range(n)],
                                     hallways=hallways, true_labels=true_labels,
                                     source=f"random map {seed}")
    seg_map = assign_hallway_frames(seg_map)
    seg_map.labels = rng.integers(UNLABELLED, 3, size=n).astype(np.int8)
    if optional:
        raw = rng.dirichlet(np.ones(3), size=n)
        seg_map.marginals = raw
        seg_map.support = rng.integers(0, 500, size=n)
        seg_map.scan_support = rng.integers(0, 50, size=n)
    return seg_map


def assert_same_map(a: SegmentMap, b: SegmentMap, *, frames: bool = True) -> None:
    """Every field equal, floats bit for bit."""
    assert a.ids == b.ids
    for name in ("starts", "ends", "hallways", "sides", "true_labels", "labels"):
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name), err_msg=name)
    for name in ("marginals", "support", "scan_support"):
        x, y = getattr(a, name), getattr(b, name)
        assert (x is None) == (y is None), name
        if x is not None:
            np.testing.assert_array_equal(x, y, err_msg=name)
    if frames:
        assert a.frames == b.frames
    assert (a.units, a.frame) == (b.units, b.frame)
