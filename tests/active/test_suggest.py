"""Suggestion ranking: entropy, exclusions, spread over hallway sides, determinism."""

from __future__ import annotations

import numpy as np
import pytest

from romap.active import rank_segments
from romap.active.suggest import marginal_entropy
from romap.errors import RomapError
from romap.segment_map import LEFT, NO_HALLWAY, RIGHT, SegmentMap


def test_entropy_exact() -> None:
    m = np.array([[1.0, 0.0, 0.0], [0.5, 0.5, 0.0], [1 / 3, 1 / 3, 1 / 3]])
    np.testing.assert_allclose(marginal_entropy(m), [0.0, np.log(2), np.log(3)], rtol=1e-12)


def make_map(marginals: list[list[float]], sides: list[int], hallways: list[int] | None = None,
             truth: list[int] | None = None, lengths: list[float] | None = None) -> SegmentMap:
    n = len(marginals)
    lengths = lengths or [1.0] * n
    starts = np.array([[3.0 * i, 0.0] for i in range(n)])
    ends = starts + np.array([[length, 0.0] for length in lengths])
    seg_map = SegmentMap.from_arrays(starts, ends, hallways=hallways or [0] * n, sides=sides,
                                     true_labels=truth or [-1] * n)
    seg_map.marginals = np.asarray(marginals)
    return seg_map


def test_most_uncertain_first_and_spread_over_sides() -> None:
    u, half, sure = [1 / 3] * 3, [0.5, 0.5, 0.0], [0.9, 0.05, 0.05]
    seg_map = make_map([u, u, half, sure], [LEFT, LEFT, RIGHT, RIGHT])
    # 0 (entropy ln 3) first; 1 is halved by the pick on its side (0.55 < ln 2 = 0.69): 2 next
    assert rank_segments(seg_map) == [0, 2, 1, 3]
    assert rank_segments(seg_map, 2) == [0, 2]


def test_excludes_labelled_and_outside_hallways() -> None:
    u = [1 / 3] * 3
    seg_map = make_map([u, u, u, u], [LEFT, RIGHT, LEFT, RIGHT],
                       hallways=[0, 0, NO_HALLWAY, 0], truth=[-1, 0, -1, -1])
    assert sorted(rank_segments(seg_map)) == [0, 3]
    assert rank_segments(seg_map, 10) == rank_segments(seg_map)


def test_ties_go_to_longer_then_lower_index() -> None:
    u = [1 / 3] * 3
    seg_map = make_map([u, u, u], [LEFT, RIGHT, LEFT], hallways=[0, 1, 2],
                       lengths=[1.0, 2.0, 1.0])
    assert rank_segments(seg_map) == [1, 0, 2]


def test_needs_marginals() -> None:
    seg_map = make_map([[1 / 3] * 3], [LEFT])
    seg_map.marginals = None
    with pytest.raises(RomapError, match="marginals"):
        rank_segments(seg_map)
