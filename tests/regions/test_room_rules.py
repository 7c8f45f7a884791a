"""Room rules: the labels a room's geometry rules out, removed from the model's labelling."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from romap.labels import Label
from romap.regions.room_rules import (
    apply_room_rules,
    distance_to_outline,
    free_standing,
    line_distance,
)
from romap.segment_map import NO_REGION, Region, SegmentMap

SQUARE = np.array([[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]])


def _room(kind: str = "room") -> Region:
    return Region(3, kind, SQUARE, (((0.0, 0.0), (4.0, 0.0)),), NO_REGION)


def _view() -> SegmentMap:
    """Four segments of a 4 x 4 m room: on the bottom wall, a box in the middle, one 0.3 m
    inside the outline, and one against the left wall on no wall line."""
    starts = np.array([[0.5, 0.0], [1.6, 2.0], [1.0, 3.7], [0.05, 1.0]])
    ends = np.array([[3.5, 0.0], [2.4, 2.0], [1.8, 3.7], [0.05, 1.8]])
    groups = np.array([0, -1, -1, -1])
    n = len(starts)
    return SegmentMap.from_arrays(starts, ends, hallways=np.zeros(n, dtype=np.int64),
                                  wall_groups=groups)


def _labelled(view: SegmentMap, marginals: np.ndarray) -> SegmentMap:
    return replace(view, labels=np.argmax(marginals, axis=1).astype(np.int8),
                   marginals=marginals)


def test_distance_to_outline_exact() -> None:
    pts = np.array([[2.0, 2.0], [1.0, 0.5], [5.0, 5.0], [2.0, -1.0], [4.0, 2.0]])
    np.testing.assert_allclose(distance_to_outline(pts, SQUARE),
                               [2.0, 0.5, np.sqrt(2.0), 1.0, 0.0])


def test_free_standing_needs_inside_and_margin() -> None:
    view = _view()
    assert free_standing(view, SQUARE, 0.5).tolist() == [False, True, False, False]
    assert free_standing(view, SQUARE, 0.2).tolist() == [False, True, True, False]
    assert not free_standing(view, SQUARE[:2], 0.5).any()  # no polygon: nothing stands free


def test_rules_condition_the_marginals() -> None:
    view = _view()
    marginals = np.array([[0.7, 0.2, 0.1], [0.5, 0.4, 0.1], [0.6, 0.3, 0.1], [0.5, 0.1, 0.4]])
    out = apply_room_rules(view, _room(), _labelled(view, marginals), margin=0.5,
                           long_wall=None)
    # on a wall line: untouched
    np.testing.assert_array_equal(out.marginals[0], marginals[0])
    assert out.labels[0] == Label.WALL
    # free-standing box: Other only
    np.testing.assert_allclose(out.marginals[1], [0.0, 0.0, 1.0])
    assert out.labels[1] == Label.OTHER
    # on no wall line, not free-standing: not Wall, Door and Other renormalised
    np.testing.assert_allclose(out.marginals[2], [0.0, 0.75, 0.25])
    assert out.labels[2] == Label.DOOR
    np.testing.assert_allclose(out.marginals[3], [0.0, 0.2, 0.8])
    assert out.labels[3] == Label.OTHER
    np.testing.assert_allclose(out.marginals.sum(axis=1), 1.0)


def test_rules_keep_allowed_labels_and_split_evenly_when_nothing_is_left() -> None:
    view = _view()
    certain = np.tile([1.0, 0.0, 0.0], (4, 1))
    labelled = replace(_labelled(view, certain), labels=np.array([0, 0, 1, 0], dtype=np.int8))
    out = apply_room_rules(view, _room(), labelled, margin=0.5, long_wall=None)
    assert out.labels.tolist() == [Label.WALL, Label.OTHER, Label.DOOR, Label.OTHER]
    np.testing.assert_allclose(out.marginals[1], [0.0, 0.0, 1.0])
    np.testing.assert_allclose(out.marginals[2], [0.0, 0.5, 0.5])
    assert labelled.labels[1] == Label.WALL  # the input is left alone


def test_rules_without_marginals_and_without_free_rule() -> None:
    view = _view()
    labelled = replace(view, labels=np.zeros(4, dtype=np.int8), marginals=None)
    out = apply_room_rules(view, _room("hall"), labelled, margin=None)
    assert out.labels.tolist() == [Label.WALL, Label.OTHER, Label.OTHER, Label.OTHER]
    assert out.marginals is None


def test_long_wall_rule_makes_long_pieces_of_a_wall_line_wall_only() -> None:
    view = _view()  # segment 0: 3 m on wall line 0; segment 1: 0.8 m box, free-standing
    marginals = np.array([[0.1, 0.3, 0.6], [0.5, 0.4, 0.1], [0.6, 0.3, 0.1], [0.5, 0.1, 0.4]])
    out = apply_room_rules(view, _room(), _labelled(view, marginals), margin=0.5, long_wall=2.0)
    np.testing.assert_allclose(out.marginals[0], [1.0, 0.0, 0.0])
    assert out.labels[0] == Label.WALL
    # a segment shorter than the threshold keeps its Door/Other: 3 m is not >= 3.5 m
    kept = apply_room_rules(view, _room(), _labelled(view, marginals), margin=0.5,
                            long_wall=3.5)
    np.testing.assert_array_equal(kept.marginals[0], marginals[0])
    assert kept.labels[0] == Label.OTHER


def test_long_wall_rule_needs_the_segment_on_its_line_and_yields_to_free_standing() -> None:
    starts = np.array([[0.5, 0.0], [0.8, 2.0], [0.05, 0.5], [0.5, 0.4], [0.5, 0.2]])
    ends = np.array([[3.5, 0.0], [3.2, 2.0], [0.05, 3.5], [3.5, 0.4], [3.5, 0.2]])
    view = SegmentMap.from_arrays(starts, ends, hallways=np.zeros(5, dtype=np.int64),
                                  wall_groups=np.array([0, 1, -1, 0, 0]))
    room = Region(3, "room", SQUARE, (((0.0, 0.0), (4.0, 0.0)), ((0.0, 2.0), (4.0, 2.0))),
                  NO_REGION)
    np.testing.assert_allclose(line_distance(view, room), [0.0, 0.0, np.inf, 0.4, 0.2],
                               atol=1e-12)
    labelled = replace(view, labels=np.full(5, Label.OTHER, dtype=np.int8), marginals=None)
    out = apply_room_rules(view, room, labelled, margin=0.5, long_wall=2.0, on_line=0.25)
    # on its line: Wall; 2.4 m but free-standing in the room's middle: Other; on no line:
    # Other; 0.4 m in front of its line (furniture): Other; 0.2 m off it: Wall
    assert out.labels.tolist() == [Label.WALL, Label.OTHER, Label.OTHER, Label.OTHER,
                                   Label.WALL]


@pytest.mark.parametrize("kind", ["hallway"])
def test_hallways_are_left_alone(kind: str) -> None:
    view = _view()
    labelled = _labelled(view, np.tile([1.0, 0.0, 0.0], (4, 1)))
    assert apply_room_rules(view, _room(kind), labelled) is labelled


def test_long_wall_rule_holds_in_rooms_only() -> None:
    view = _view()
    labelled = replace(view, labels=np.full(4, Label.OTHER, dtype=np.int8), marginals=None)
    room = apply_room_rules(view, _room("room"), labelled, margin=0.5, long_wall=2.0)
    hall = apply_room_rules(view, _room("hall"), labelled, margin=0.5, long_wall=2.0)
    assert room.labels[0] == Label.WALL
    assert hall.labels[0] == Label.OTHER
