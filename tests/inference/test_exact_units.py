"""Exact units: numba enumeration against brute-force enumeration through the numpy model."""

from __future__ import annotations

import numpy as np
import pytest

from romap.inference.exact import enumerate_features, exact_marginals
from romap.inference.exact_units import exact_unit, is_exact, marginals_from_energies
from romap.inference.kernel_enumerate import kernel_energies
from romap.model import build_instances
from romap.segment_map import SegmentMap
from tests.model.factories import fitted_model, synthetic_map


def room_map() -> SegmentMap:
    """A small room with three wall lines (Wall-object groups 0, 1, 2) as a region's view."""
    starts = [[0, 0], [2.1, 0.02], [4, 0], [4, 2.5], [0, 3], [2.0, 3.0]]
    ends = [[2, 0], [3.9, 0.0], [4, 2.4], [4, 3.0], [1.8, 3.0], [2.9, 3.0]]
    seg_map = SegmentMap.from_arrays(starts, ends, sides=[-1] * 6)
    seg_map.hallways[:] = 0
    seg_map.wall_groups = np.array([0, 0, 1, 1, 2, 2])
    return seg_map


@pytest.mark.parametrize(("features", "seed", "scale", "n"), [
    ("lengths", 0, 1.0, 5), ("lengths+neighbors", 1, 1.0, 6), ("all", 2, 0.5, 6),
    ("all", 3, 2.0, 7), ("all_u", 4, 1.0, 5), ("all_ud", 5, 1.0, 5),
])
def test_kernel_energies_equal_brute_force(features: str, seed: int, scale: float,
                                           n: int) -> None:
    model = fitted_model(features, seed=seed, scale=scale)
    (inst,) = build_instances(synthetic_map(np.random.default_rng(seed), n))
    _, feats = enumerate_features(model, inst)
    brute = feats @ model.weights
    fast = kernel_energies(model, inst)
    np.testing.assert_allclose(fast, brute, rtol=1e-9, atol=1e-9 * np.abs(brute).max())


def test_exact_unit_marginals_and_best_labelling_on_a_room() -> None:
    model = fitted_model("all", seed=7, scale=1.0)
    (inst,) = build_instances(room_map())
    assert inst.n_groups == 3
    ex = exact_unit(model, inst)
    marg, log_z = exact_marginals(model, inst)
    np.testing.assert_allclose(ex.marginals, marg, atol=1e-12)
    assert ex.log_z == pytest.approx(log_z, rel=1e-12)
    labellings, feats = enumerate_features(model, inst)
    np.testing.assert_array_equal(ex.best_labels, labellings[np.argmax(feats @ model.weights)])


def test_marginals_from_energies_by_hand() -> None:
    # two segments: energies of (0,0), (0,1), ..., (2,2); segment 0 is the slow digit
    e = np.log(np.arange(1.0, 10.0))
    marg, log_z = marginals_from_energies(e, 2)
    assert log_z == pytest.approx(np.log(45.0))
    np.testing.assert_allclose(marg[0], np.array([6, 15, 24]) / 45)
    np.testing.assert_allclose(marg[1], np.array([12, 15, 18]) / 45)


def test_exact_budget() -> None:
    assert is_exact(9, 3**9) and not is_exact(10, 3**9)
    assert not is_exact(1, 0) and not is_exact(0, 3**9)
