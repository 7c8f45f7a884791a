"""Wall-object groups: sides cut into bounded runs, the map's ``wall_groups``, groups without
a Wall; kernel = reference and conditionals = enumeration on grouped units."""

from __future__ import annotations

import numpy as np
import pytest

from romap.inference.exact import exact_marginals
from romap.model import LabelView, build_instances
from romap.model import wall_groups as wg
from romap.segment_map import NO_WALL_GROUP, SegmentMap
from tests.inference.sweeps import assert_kernel_matches_reference_on
from tests.model.factories import fitted_model, synthetic_map


def _room(rng: np.random.Generator) -> SegmentMap:
    """A 6 m x 4 m room: each wall a run of segments (group = wall), one clutter segment in no
    group, a door in the top wall."""
    starts, ends, groups, labels = [], [], [], []
    corners = [(0.0, 0.0), (6.0, 0.0), (6.0, 4.0), (0.0, 4.0)]
    for g in range(4):
        p, q = np.array(corners[g]), np.array(corners[(g + 1) % 4])
        cuts = np.linspace(0.0, 1.0, 4)
        for i in range(3):
            a = p + cuts[i] * (q - p) + rng.normal(0, 0.01, 2)
            b = p + cuts[i + 1] * (q - p) + rng.normal(0, 0.01, 2)
            starts.append(a)
            ends.append(b)
            groups.append(g)
            labels.append(1 if (g == 2 and i == 1) else 0)
    starts.append([2.0, 2.0])
    ends.append([2.5, 2.3])
    groups.append(NO_WALL_GROUP)
    labels.append(2)
    m = SegmentMap.from_arrays(np.array(starts), np.array(ends), hallways=[0] * len(labels),
                               true_labels=labels)
    m.wall_groups = np.array(groups)
    return m


def test_sides_are_cut_into_runs_of_bounded_extent() -> None:
    rng = np.random.default_rng(0)
    inst = build_instances(synthetic_map(rng, 400, angle=0.0))[0]  # about 240 m long
    assert inst.n_groups >= 6
    for g in range(inst.n_groups):
        members = inst.members(g)
        assert len(set(inst.side[members])) == 1  # a run never mixes sides
        mid = 0.5 * (inst.a + inst.b)[members]
        assert np.ptp(mid[:, 0]) <= wg.MAX_WALL_EXTENT
        side = int(inst.side[members[0]])
        np.testing.assert_array_equal(inst.outward[g], wg.SIDE_OUTWARD[side])
    assert np.all(inst.group >= 0)
    assert sorted(inst.group_members.tolist()) == list(range(inst.n))


def test_short_hallway_keeps_one_group_per_side() -> None:
    inst = build_instances(synthetic_map(np.random.default_rng(1), 40))[0]
    assert inst.n_groups == 2
    np.testing.assert_array_equal(inst.group, inst.side)


def test_map_wall_groups_are_used_and_renumbered() -> None:
    m = _room(np.random.default_rng(2))
    m.wall_groups = np.where(m.wall_groups >= 0, 10 * m.wall_groups + 7, NO_WALL_GROUP)
    (inst,) = build_instances(m)
    assert inst.n_groups == 4
    assert inst.group[-1] == wg.NO_GROUP
    for g in range(4):
        members = inst.members(g)
        assert len(set(m.wall_groups[inst.index[members]])) == 1
        mid = (0.5 * (inst.a + inst.b)[members]).mean(axis=0)
        assert mid @ inst.outward[g] > 0  # outward: away from the room's centre
        assert np.hypot(*inst.outward[g]) == pytest.approx(1.0)


def test_group_without_wall_is_defined() -> None:
    m = _room(np.random.default_rng(3))
    model = fitted_model("all", seed=0)
    (inst,) = build_instances(m)
    labels = np.full(inst.n, 2)  # no Wall anywhere: every group lacks its Wall object
    labels[0] = 0  # one Wall in group 0
    view = LabelView.create(inst, labels)
    f = dict(zip(model.feature_names, model.features(view), strict=True))
    assert all(np.isfinite(v) for v in f.values())
    in_walled_group = np.count_nonzero(inst.group == inst.group[0]) - 1
    assert f["no_wall:O"] == inst.n - 1 - in_walled_group


@pytest.mark.parametrize(("seed", "features", "scale"),
                         [(0, "all", 1.0), (1, "all", 1.0), (4, "rows", 1.0), (0, "all_u", 0.3)])
def test_kernel_matches_reference_on_runs_and_rooms(seed: int, features: str, scale: float,
                                                    monkeypatch: pytest.MonkeyPatch) -> None:
    """(``all_u`` at scale 1 labels the whole room Wall within 6 sweeps: a weaker model keeps
    the chains moving, so the comparison sees label changes.)"""
    rng = np.random.default_rng(seed)
    model = fitted_model(features, seed=seed, scale=scale)
    (room,) = build_instances(_room(rng))
    trace = assert_kernel_matches_reference_on(model, room, rng, 6)
    assert len({tuple(t) for t in trace}) > 1
    monkeypatch.setattr(wg, "MAX_WALL_EXTENT", 4.0)
    hall = build_instances(synthetic_map(rng, 30))[0]
    assert hall.n_groups >= 6
    trace = assert_kernel_matches_reference_on(model, hall, rng, 6)
    assert len({tuple(t) for t in trace}) > 1


@pytest.mark.parametrize("features", ["all", "rows", "all_u"])
def test_conditionals_match_enumeration_with_groups(features: str) -> None:
    """p(y_k | y_-k) from the local features equals the ratio of enumerated joint scores."""
    rng = np.random.default_rng(4)
    model = fitted_model(features, seed=1, scale=0.5)
    m = _room(rng)
    keep = np.array([0, 1, 3, 4, 7, 8, 12])  # seven segments in four groups (one without)
    (inst,) = build_instances(m.subset(keep))
    assert inst.n <= 12
    marg, _ = exact_marginals(model, inst)
    assert np.all(np.isfinite(marg))
    view = LabelView.create(inst, rng.integers(0, 3, inst.n))
    for k in range(inst.n):
        scores = []
        for lab in range(3):
            scores.append(model.energy(LabelView.create(inst, view.changed(k, lab).labels)))
        want = np.exp(np.array(scores) - max(scores))
        np.testing.assert_allclose(model.conditional_proba(view, k), want / want.sum(),
                                   rtol=1e-9)
