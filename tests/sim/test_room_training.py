"""Room training data: room and hall units with truth, cached building maps, the shipped file."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from romap.learning.model_file import read_training_record
from romap.regions import find_regions
from romap.regions.room_model import ROOM_SIGMA, TRAINING_SEEDS, room_model_path
from romap.sim import room_training
from romap.sim.room_training import building_map_path, building_maps, room_units
from tests.regions.world import corridor_and_room


def _map_with_truth():
    grid, seg_map, path = corridor_and_room()
    m = find_regions(grid, seg_map, path).seg_map
    truth = np.zeros(len(m), dtype=np.int8)
    truth[-1] = -1  # one room segment without truth
    return replace(m, true_labels=truth)


def test_room_units_hold_rooms_only_and_only_segments_with_truth() -> None:
    m = _map_with_truth()
    units = room_units(m)
    rooms = [r for r in m.region_table.values() if r.kind != "hallway"]
    assert [r.id for _, r in units] == [r.id for r in rooms]
    view, region = units[0]
    in_room = np.flatnonzero(m.regions == region.id)
    assert len(view) == int(np.sum(m.true_labels[in_room] >= 0))
    assert np.all(view.true_labels >= 0) and np.all(view.hallways == 0)


def test_building_maps_are_simulated_once_then_read(tmp_path, monkeypatch) -> None:
    calls = []

    def fake(seed: int):
        calls.append(seed)
        return _map_with_truth()

    monkeypatch.setattr(room_training, "simulate_building_map", fake)
    first = building_maps([5], tmp_path)
    again = building_maps([5], tmp_path)
    assert calls == [5]
    np.testing.assert_array_equal(first[0].regions, again[0].regions)
    assert building_map_path(tmp_path, 5).is_file()


def test_shipped_room_model_records_its_training() -> None:
    record = read_training_record(room_model_path())
    assert record["simulated"]["seeds"] == list(TRAINING_SEEDS)
    assert min(TRAINING_SEEDS) >= room_training.FIRST_TRAINING_SEED  # never the report seeds
    assert record["sigma"] == ROOM_SIGMA and record["features"] == "all"
    assert "romap.regions.room_model" in record["command"]


def test_jittered_keeps_lengths_labels_and_groups_and_moves_by_the_given_amounts() -> None:
    m = _map_with_truth()
    rng = np.random.default_rng(3)
    j = room_training.jittered(m, rng, angle=np.deg2rad(2.0), offset=0.03)
    np.testing.assert_allclose(j.lengths, m.lengths, rtol=1e-12)
    assert np.array_equal(j.true_labels, m.true_labels)
    assert np.array_equal(j.wall_groups, m.wall_groups)
    cos = np.abs(np.sum(j.directions * m.directions, axis=1))
    turn = np.arccos(np.clip(cos, -1.0, 1.0))
    assert np.all(turn < np.deg2rad(2.0) * 6) and np.any(turn > 0)
    # the midpoint moves along the (turned) segment's normal only
    move = j.midpoints - m.midpoints
    along = np.abs(np.sum(move * j.directions, axis=1))
    np.testing.assert_allclose(along, 0.0, atol=1e-9 * max(1.0, float(np.abs(m.starts).max())))
    assert np.all(np.hypot(*move.T) < 0.03 * 6)


def test_jittered_with_zero_sizes_is_the_unit_and_with_jittered_doubles_the_units() -> None:
    m = _map_with_truth()
    same = room_training.jittered(m, np.random.default_rng(0), angle=0.0, offset=0.0)
    np.testing.assert_allclose(same.starts, m.starts, rtol=0, atol=1e-12)
    np.testing.assert_allclose(same.ends, m.ends, rtol=0, atol=1e-12)
    units = room_training.with_jittered([m, m], seed=5)
    again = room_training.with_jittered([m, m], seed=5)
    assert len(units) == 4 and units[0] is m
    assert np.array_equal(units[3].starts, again[3].starts)
    assert not np.allclose(units[2].starts, units[3].starts)
