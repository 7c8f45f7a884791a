"""The uniform baseline for Doors and Others of a Wall-object group without Walls."""

from __future__ import annotations

import math

import numpy as np
import pytest

from romap.model import LabelView, RomapModel, build_instances
from romap.model.templates_empty import WallRelationUniform
from romap.model.templates_wall import WallRelation
from romap.segment_map import SegmentMap
from tests.model.factories import fitted_model, synthetic_map


def _two_groups() -> SegmentMap:
    """Group 0: two wall pieces and a door; group 1: two pieces; one segment in no group."""
    starts = [[0, 0], [3, 0.0], [2.0, 0.1], [0, 3], [2, 3], [1, 1.5]]
    ends = [[2, 0], [5, 0.0], [2.9, 0.1], [1.8, 3], [4, 3], [1.5, 1.6]]
    seg_map = SegmentMap.from_arrays(starts, ends, sides=[-1] * 6)
    seg_map.hallways[:] = 0
    seg_map.wall_groups = np.array([0, 0, 0, 1, 1, -1])
    return seg_map


@pytest.fixture(scope="module")
def templates():
    model = fitted_model("all_u", seed=0)
    uniform = model.template("wall_relation_u")
    plain = WallRelation()
    plain.set_params(uniform.get_params())
    return plain, uniform


def test_an_empty_group_scores_one_uniform_bin(templates) -> None:
    plain, uniform = templates
    (inst,) = build_instances(_two_groups())
    labels = np.array([0, 0, 1, 2, 1, 2])  # group 1 holds no Wall
    view = LabelView.create(inst, labels)
    got, base = uniform.terms(view, np.arange(6)), plain.terms(view, np.arange(6))
    ud, ua = -math.log(40), -math.log(9)
    assert uniform.uniform_logp() == pytest.approx((ud, ua), rel=1e-15)
    np.testing.assert_array_equal(got[:3], base[:3])  # a group with a Wall: unchanged
    np.testing.assert_array_equal(got[3], [0.0, 0.0, ud, ua])  # an Other: columns distance:O
    np.testing.assert_array_equal(got[4], [ud, ua, 0.0, 0.0])  # a Door: distance:D, angle:D
    np.testing.assert_array_equal(got[5], np.zeros(4))  # no group: no wall under any labels
    np.testing.assert_array_equal(base[3:], np.zeros((3, 4)))


def test_walled_labellings_equal_the_plain_relation() -> None:
    """Where every group has a Wall, ``all_u`` is ``all`` feature for feature."""
    rng = np.random.default_rng(2)
    u, a = fitted_model("all_u", seed=1), fitted_model("all", seed=1)
    for _ in range(10):
        (inst,) = build_instances(synthetic_map(rng, 12))
        labels = rng.integers(0, 3, inst.n)
        for g in range(inst.n_groups):
            labels[inst.members(g)[:1]] = 0
        view = LabelView.create(inst, labels)
        np.testing.assert_array_equal(u.features(view), a.features(view))


def test_emptying_a_group_now_costs_its_doors_and_others() -> None:
    """The reason for the template: with positive relation weights, removing the only Wall of a
    group no longer drops the group's negative distance/angle terms for free."""
    model = RomapModel.from_feature_set("all_u").fit_submodels([_two_groups_labelled()])
    (inst,) = build_instances(_two_groups())
    empty = LabelView.create(inst, np.array([0, 0, 1, 2, 2, 2]))
    sl = model.slices["wall_relation_u"]
    f_empty = model.features(empty)[sl]
    # group 1's two Others pay one uniform bin each; segment 5 (no group) pays nothing
    assert f_empty[2] == pytest.approx(2 * -math.log(40), rel=1e-12)
    assert f_empty[3] == pytest.approx(2 * -math.log(9), rel=1e-12)
    plain = RomapModel.from_feature_set("all").fit_submodels([_two_groups_labelled()])
    assert plain.features(empty)[plain.slices["wall_relation"]][2:].tolist() == [0.0, 0.0]


def _two_groups_labelled() -> SegmentMap:
    seg_map = _two_groups()
    seg_map.true_labels[:] = [0, 0, 1, 0, 2, 2]
    return seg_map


def test_registered_and_in_its_feature_set() -> None:
    model = RomapModel.from_feature_set("all_u")
    assert isinstance(model.template("wall_relation_u"), WallRelationUniform)
    assert "wall_relation" not in [t.name for t in model.templates]
