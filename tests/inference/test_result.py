"""The sample accumulator's counts: chunked recording equals counting the whole trace."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from romap.inference.result import SampleAccumulator, label_counts
from romap.model.instance import build_instances
from romap.segment_map import SegmentMap


def _reference_counts(trace: np.ndarray) -> np.ndarray:
    return np.stack([(trace == lab).sum(axis=0) for lab in range(3)], axis=1)


def test_label_counts_match_comparisons() -> None:
    trace = np.random.default_rng(0).integers(0, 3, size=(37, 9)).astype(np.int8)
    assert np.array_equal(label_counts(trace), _reference_counts(trace))
    assert np.array_equal(label_counts(trace[:0]), np.zeros((9, 3), dtype=np.int64))


@pytest.mark.parametrize("cuts", [[], [3], [7, 25], [1, 2, 3, 10, 11, 30, 39]])
def test_chunked_record_counts_halves(cuts: list[int]) -> None:
    """Any chunking gives the counts and R-hat half counts of the whole trace."""
    seg_map = SegmentMap.from_arrays([[0, 1], [2, 1], [0, -1]], [[1.9, 1], [4, 1], [4, -1]],
                                     sides=[1, 1, -1])
    inst = build_instances(seg_map)[0]
    n_sweeps, burn_in, c = 40, 9, 1  # 31 kept: halves of 15 (the middle sample in neither)
    rng = np.random.default_rng(1)
    trace = rng.integers(0, 3, size=(n_sweeps, inst.n)).astype(np.int8)
    feats = rng.normal(size=(n_sweeps, 4))
    acc = SampleAccumulator(len(seg_map), 2, n_sweeps, burn_in, n_features=4, n_temps=1)
    bounds = [0, *cuts, n_sweeps]
    for at, end in itertools.pairwise(bounds):
        acc.record(inst, c, at, trace=trace[at:end], feats=feats[at:end], weights=np.ones(4))
    kept = trace[burn_in:]
    half = len(kept) // 2
    assert np.array_equal(acc.counts[inst.index], _reference_counts(kept))
    assert np.array_equal(acc.half_counts[2 * c, inst.index], _reference_counts(kept[:half]))
    assert np.array_equal(acc.half_counts[2 * c + 1, inst.index],
                          _reference_counts(kept[-half:]))
    assert not acc.half_counts[0].any()
    assert np.allclose(acc.sample_feats[c], feats[burn_in:])
