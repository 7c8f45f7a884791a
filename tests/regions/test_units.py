"""Labelling units: the views the model labels per region, and the pipeline labelling them."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from romap import pipeline
from romap.labels import Label
from romap.learning.defaults import default_model_path
from romap.regions import find_regions, units
from romap.regions.room_model import default_room_model, room_model_path
from romap.regions.units import unit_view
from romap.segment_map import NO_SIDE, SegmentMap
from tests.regions.world import corridor_and_room


def _found():
    grid, seg_map, path = corridor_and_room()
    return find_regions(grid, seg_map, path).seg_map


def test_room_unit_aggregates_per_wall_line() -> None:
    m = _found()
    room = next(r for r in m.region_table.values() if r.kind == "room")
    idx, view = unit_view(m, room)
    assert idx.tolist() == list(range(5, 10))
    assert np.all(view.hallways == 0) and view.frames == {}
    np.testing.assert_array_equal(view.wall_groups, m.wall_groups[idx])
    assert np.all(view.sides == NO_SIDE)


def test_room_unit_per_side_stand_in_uses_two_parallel_wall_lines(monkeypatch) -> None:
    monkeypatch.setattr(units, "MODEL_HONOURS_WALL_GROUPS", False)
    m = _found()
    room = next(r for r in m.region_table.values() if r.kind == "room")
    idx, view = unit_view(m, room)
    assert idx.tolist() == list(range(5, 10))
    assert np.all(view.hallways == 0) and list(view.frames) == [0]
    assert view.frames[0].width == pytest.approx(4.0, abs=0.05)
    groups = m.wall_groups[idx]
    sided = view.sides != NO_SIDE
    # exactly the segments of two wall lines have sides, one line on each side
    assert len(set(groups[sided])) == 2
    assert len(set(view.sides[sided])) == 2
    assert not np.isin(groups[~sided], groups[sided]).any()


def test_hallway_unit_is_the_hallway() -> None:
    m = _found()
    hallway = next(r for r in m.region_table.values() if r.kind == "hallway")
    idx, view = unit_view(m, hallway)
    assert idx.tolist() == list(range(5))
    np.testing.assert_array_equal(view.sides, m.sides[idx])
    assert view.frames == {hallway.hallway: m.frames[hallway.hallway]}


class _Recorder:
    """A labeller that labels everything Wall and records each view's seed and size."""

    def __init__(self) -> None:
        self.seed = 7
        self.calls: list[tuple[int, int]] = []

    def predict(self, seg_map: SegmentMap) -> SegmentMap:
        self.calls.append((self.seed, len(seg_map)))
        n = len(seg_map)
        return replace(seg_map, labels=np.full(n, int(Label.WALL)),
                       marginals=np.tile([1.0, 0.0, 0.0], (n, 1)))


def test_pipeline_labels_every_region() -> None:
    m = _found()
    regions = m.regions.copy()
    regions[0] = -1  # one segment in no region
    m = replace(m, regions=regions)
    labeler = _Recorder()
    out = pipeline.label_hallways(m, labeler, room_model=labeler)
    assert np.all(out.labels[1:] == int(Label.WALL))
    assert out.labels[0] < 0
    assert np.isnan(out.marginals[0]).all()  # unlabelled: null marginals, not 1/3 each
    # one call per region, each with its own seed
    assert sorted(n for _, n in labeler.calls) == [4, 5]
    assert len({s for s, _ in labeler.calls}) == 2
    assert "1 segments in no region" in pipeline.region_summary(out)



def test_rooms_get_the_room_model_with_the_hallway_labellers_seed(monkeypatch) -> None:
    m = _found()
    hallways, rooms = _Recorder(), _Recorder()
    rooms.seed = 0
    monkeypatch.setattr("romap.regions.room_model.default_room_model", lambda: rooms)
    pipeline.label_hallways(m, hallways)
    assert [n for _, n in hallways.calls] == [5]  # the hallway
    assert [n for _, n in rooms.calls] == [5]  # the room
    assert rooms.seed == hallways.seed == 7


def test_shipped_room_model_loads_and_labels_a_room() -> None:
    m = _found()
    room = next(r for r in m.region_table.values() if r.kind == "room")
    _, view = unit_view(m, room)
    out = default_room_model().predict(view)
    assert out.labels.shape == (len(view),) and np.all(out.labels >= 0)
    assert room_model_path().read_text() != default_model_path().read_text()
