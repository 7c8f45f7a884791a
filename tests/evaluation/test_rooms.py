"""ipa room-segmentation scores and doorway matching against hand-computed answers."""

import numpy as np
import pytest

from romap.evaluation.rooms import doorway_scores, room_scores


def test_perfect_segmentation_scores_one() -> None:
    truth = np.full((10, 10), -1)
    truth[:, :5], truth[:, 5:] = 0, 1
    found = np.where(truth >= 0, truth + 7, -1)  # ids differ, partition is the same
    s = room_scores(truth, found, cell_area=0.25)
    assert (s.recall, s.precision, s.n_true, s.n_found) == (1.0, 1.0, 2, 2)


def test_merged_and_split_rooms_by_hand() -> None:
    truth = np.zeros((4, 10), dtype=int)
    truth[:, 6:] = 1            # rooms of 24 and 16 cells
    merged = np.zeros_like(truth)  # one region over both
    s = room_scores(truth, merged, cell_area=1.0)
    assert s.recall == pytest.approx(1.0) and s.precision == pytest.approx(24 / 40)
    split = truth.copy()
    split[:, :3] = 5            # room 0 cut into 12 + 12 cells
    s = room_scores(truth, split, cell_area=1.0)
    assert s.recall == pytest.approx((12 / 24 + 1.0) / 2)
    assert s.precision == pytest.approx(1.0)


def test_small_rooms_are_ignored_and_unassigned_cells_count_against() -> None:
    truth = np.zeros((10, 10), dtype=int)
    truth[0, 0] = 3             # a 0.04 m² "room": below 1 m²
    found = np.zeros_like(truth)
    found[5:, :] = -1           # half of room 0 in no region
    s = room_scores(truth, found, cell_area=0.04)
    assert s.n_true == 1 and s.recall == pytest.approx(49 / 99)
    assert s.n_found == 1 and s.precision == pytest.approx(49 / 50)
    with pytest.raises(ValueError, match="differ in shape"):
        room_scores(truth, found[:5], cell_area=1.0)


def test_doorways_match_one_to_one_within_the_radius() -> None:
    truth = [(0.0, 0.0), (5.0, 0.0), (10.0, 0.0)]
    found = [(0.3, 0.0), (0.1, 0.1), (5.6, 0.0), (10.0, 0.4)]
    s = doorway_scores(truth, found)
    assert (s.matched, s.n_true, s.n_found) == (2, 3, 4)
    assert s.recall == pytest.approx(2 / 3) and s.precision == pytest.approx(2 / 4)
    empty = doorway_scores(truth, np.zeros((0, 2)))
    assert empty.recall == 0.0 and np.isnan(empty.precision)
