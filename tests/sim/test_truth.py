"""Truth of extracted segments and extraction scores on a hand-made world."""

from __future__ import annotations

import numpy as np
import pytest

from romap.labels import UNLABELLED, Label
from romap.segment_map import SegmentMap
from romap.sim import assign_truth, extraction_scores, hit_counts, labelling_scores
from romap.sim.truth import detection_scores
from romap.sim.world import Clutter, Door, Wall, World

W, D, OT = int(Label.WALL), int(Label.DOOR), int(Label.OTHER)


def _world() -> World:
    walls = [Wall("bw0", np.array([[0.0, 0.0], [3.0, 0.0]])),
             Wall("bw1", np.array([[4.0, 0.0], [10.0, 0.0]])),
             Wall("tw0", np.array([[0.0, 2.0], [4.0, 2.0]])),
             Wall("tw1", np.array([[4.9, 2.0], [10.0, 2.0]]))]
    doors = [Door("bdoor", (3.0, 0.0), (4.0, 0.0), (0.0, -1.0), 0.1),
             Door("tdoor", (4.0, 2.0), (4.9, 2.0), (0.0, 1.0), 0.0)]  # flush with the wall
    box = Clutter("box", "box", np.array([[6.0, 0.3], [6.5, 0.3], [6.5, 0.55], [6.0, 0.55]]))
    return World(walls=walls, doors=doors, clutter=[box])


SEGMENTS = [  # (start, end), expected true label
    (((0.02, 0.01), (2.95, 0.0)), W),      # one wall piece: recovered
    (((3.05, -0.11), (3.95, -0.09)), D),   # the recessed door: recovered
    (((4.1, 0.0), (6.0, 0.01)), W),        # the long wall piece in two: split
    (((6.2, 0.0), (9.9, 0.0)), W),
    (((20.0, 20.0), (21.0, 20.0)), OT),    # nothing there: spurious, Other
    (((0.0, 2.0), (10.0, 2.0)), W),        # wall, flush door, wall as one: merged
    (((6.02, 0.3), (6.48, 0.31)), OT),     # the face of the box towards the hallway
]


def _map() -> SegmentMap:
    starts = [s for (s, _), _ in SEGMENTS]
    ends = [e for (_, e), _ in SEGMENTS]
    return SegmentMap.from_arrays(starts, ends)


def test_segments_take_the_label_of_the_surface_most_points_lie_on() -> None:
    seg_map, assoc = assign_truth(_map(), _world())
    assert list(seg_map.true_labels) == [label for _, label in SEGMENTS]
    surf = _world().surfaces()
    assert [surf.ids[k] if k >= 0 else None for k in assoc.surface] == [
        "bw0/wall", "bdoor/leaves", "bw1/wall", "bw1/wall", None, "tw1/wall", "box/edge-0"]
    assert assoc.share[0] == pytest.approx(1.0)
    assert assoc.share[5] == pytest.approx(5.1 / 10, abs=0.02)
    assert np.all(seg_map.labels == UNLABELLED)


def test_extraction_scores_count_recovered_split_merged_missed() -> None:
    world = _world()
    seg_map, assoc = assign_truth(_map(), world)
    scores = extraction_scores(seg_map, world, assoc)
    # scored: 4 wall pieces, 2 doors, 2 long box faces (jambs 0.1 m and box sides 0.25 m: short)
    assert scores["surfaces"] == 8
    counts = tuple(scores[k] for k in ("recovered", "split", "merged", "missed"))
    assert counts == (3, 1, 3, 1)
    assert scores["by_label"]["D"] == {"surfaces": 2, "recovered": 1, "split": 0, "merged": 1,
                                       "missed": 0}
    assert scores["spurious_segments"] == 1 and scores["merged_segments"] == 1
    assert scores["angle_error_deg"]["max"] == pytest.approx(
        np.degrees(np.arctan2(0.02, 0.9)), rel=1e-6)
    assert scores["offset_error_m"]["max"] == pytest.approx(0.01 + 0.0, abs=1e-9)
    # surfaces the laser never saw are not scored
    unseen = np.full(len(world.surfaces()), 100)
    unseen[world.surfaces().ids.index("box/edge-2")] = 0
    assert extraction_scores(seg_map, world, assoc, hit_counts=unseen)["missed"] == 0


def test_labelling_scores() -> None:
    truth = np.array([W, W, D, OT, OT, D])
    pred = np.array([W, D, D, OT, W, UNLABELLED])
    scores = labelling_scores(truth, pred)
    assert scores["segments"] == 5 and scores["accuracy"] == pytest.approx(3 / 5)
    assert scores["confusion"] == [[1, 1, 0], [0, 1, 0], [1, 0, 1]]


def test_hit_counts() -> None:
    hits = np.array([[0, 1, -1], [1, 1, 2]])
    ranges = np.array([[1.0, np.nan, np.nan], [1.0, 2.0, 3.0]])
    assert list(hit_counts(hits, ranges, 4)) == [1, 2, 1, 0]


def test_hidden_surfaces_do_not_take_points() -> None:
    wall = Wall("wall", np.array([[0.0, 0.0], [10.0, 0.0]]))
    # a long cabinet against the wall; its back (edge-2) is hidden behind it
    cabinet = Clutter("cab", "furniture", np.array([[2.0, 0.4], [8.0, 0.4], [8.0, 0.015],
                                                    [2.0, 0.015]]))
    world = World(walls=[wall], clutter=[cabinet])
    seg_map = SegmentMap.from_arrays([[0.0, 0.01]], [[10.0, 0.01]])
    surf = world.surfaces()
    naive, _ = assign_truth(seg_map, world)
    assert naive.true_labels[0] == OT  # 6 m of the 10 m are nearer the cabinet's back
    visible = np.array([part != "edge-2" for part in surf.parts])
    seen, assoc = assign_truth(seg_map, world, visible=visible)
    assert seen.true_labels[0] == W and assoc.share[0] > 0.98  # the sides touch the wall


def test_detection_counts_surfaces_covered_by_segments_predicted_with_their_label() -> None:
    world = _world()
    seg_map, assoc = assign_truth(_map(), world)
    seg_map.labels[:] = seg_map.true_labels  # the labeller is right about every segment...
    scores = detection_scores(seg_map, world, assoc)
    # ...yet the flush door merged into the top wall segment is not detected
    assert scores == {"W": {"visible": 4, "detected": 4}, "D": {"visible": 2, "detected": 1},
                      "O": {"visible": 2, "detected": 1}}
    seg_map.labels[1] = OT
    assert detection_scores(seg_map, world, assoc)["D"]["detected"] == 0
