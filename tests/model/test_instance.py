"""Hallway instances: neighbour pairs against brute force, sides, loose segments, size."""

from __future__ import annotations

import numpy as np

from romap.model import build_instances
from romap.model.instance import NEIGHBOUR_RADIUS, neighbour_pairs
from romap.segment_map import NO_HALLWAY, SegmentMap
from tests.model.factories import synthetic_map


def _brute_pairs(a: np.ndarray, b: np.ndarray, r: float) -> set[tuple[int, int]]:
    out = set()
    for i in range(len(a)):
        for j in range(i + 1, len(a)):
            d = min(np.hypot(*(p - q)) for p in (a[i], b[i]) for q in (a[j], b[j]))
            if d <= r:
                out.add((i, j))
    return out


def test_pairs_match_brute_force() -> None:
    rng = np.random.default_rng(0)
    for _ in range(5):
        a = rng.uniform(0, 3, size=(40, 2))
        b = a + rng.normal(0, 0.5, size=(40, 2))
        got = {tuple(p) for p in neighbour_pairs(a, b, NEIGHBOUR_RADIUS)}
        assert got == _brute_pairs(a, b, NEIGHBOUR_RADIUS)


def test_csr_lists_and_sides_are_consistent() -> None:
    inst = build_instances(synthetic_map(np.random.default_rng(2), 50))[0]
    for k in range(inst.n):
        want = {j for i, j in inst.pairs if i == k} | {i for i, j in inst.pairs if j == k}
        assert set(inst.neighbours(k)) == want
    assert sorted(np.concatenate([inst.members(0), inst.members(1)])) == list(range(inst.n))
    assert np.all(inst.side[inst.members(0)] == 0)
    assert np.all(inst.side[inst.members(1)] == 1)
    # outward normals point away from the centre line: left walls have positive offsets
    for s in (0, 1):
        mids = 0.5 * (inst.a + inst.b)[inst.members(s)]
        assert np.median(mids @ inst.outward[s]) > np.median(mids @ inst.outward[1 - s])


def test_loose_segments_form_a_sideless_instance() -> None:
    seg_map = SegmentMap.from_arrays([[0, 0], [1, 0], [5, 5]], [[1, 0], [2, 0], [6, 5]],
                                     hallways=[NO_HALLWAY] * 3)
    (inst,) = build_instances(seg_map)
    assert inst.hallway == NO_HALLWAY
    assert np.all(inst.side == -1)
    assert [tuple(p) for p in inst.pairs] == [(0, 1)]


def test_ten_thousand_segments_structure_is_linear() -> None:
    rng = np.random.default_rng(3)
    small = build_instances(synthetic_map(rng, 1000))[0]
    big = build_instances(synthetic_map(rng, 10000))[0]
    assert big.n == 10000
    assert len(big.pairs) < 10 * big.n
    assert len(big.nbr_idx) == 2 * len(big.pairs)
    ratio = len(big.pairs) / max(len(small.pairs), 1)
    assert 5 < ratio < 20  # ~10x segments -> ~10x pairs
    nbytes = sum(getattr(big, f).nbytes for f in ("a", "b", "moments", "pairs", "nbr_idx"))
    assert nbytes < 10000 * 400


def test_hallway_without_sides_gets_them_from_its_frame() -> None:
    seg_map = synthetic_map(np.random.default_rng(4), 20)
    bare = SegmentMap.from_arrays(seg_map.starts, seg_map.ends, hallways=seg_map.hallways)
    (inst,) = build_instances(bare)
    (ref,) = build_instances(seg_map)
    np.testing.assert_array_equal(inst.side, ref.side)
