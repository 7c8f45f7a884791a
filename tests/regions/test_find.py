"""find_regions on a corridor with a room behind a door, drawn into a grid."""

from __future__ import annotations

import numpy as np
import pytest

from romap.regions import RegionParams, find_regions
from romap.regions.bands import run_lengths
from romap.regions.outline import polygon_area
from romap.segment_map import NO_REGION, NO_WALL_GROUP
from tests.regions.world import corridor_and_room


@pytest.mark.parametrize("with_path", [True, False])
def test_corridor_and_room(with_path: bool) -> None:
    grid, seg_map, path = corridor_and_room()
    result = find_regions(grid, seg_map, path if with_path else None)
    table = result.regions
    kinds = sorted(r.kind for r in table.values())
    assert kinds == ["hallway", "room"]
    hallway = next(r for r in table.values() if r.kind == "hallway")
    room = next(r for r in table.values() if r.kind == "room")
    m = result.seg_map
    assert m.frames[hallway.hallway].width == pytest.approx(2.0, abs=0.05)
    # the corridor walls (segments 0-4) in the hallway, the room walls (5-9) in the room
    assert np.all(m.regions[:5] == hallway.id)
    assert np.all(m.regions[5:] == room.id)
    assert result.unassigned == 0
    # outlines: the room is 4 x 4 m (+ half the door's depth), the corridor about 20 x 2 m
    assert abs(polygon_area(room.outline)) == pytest.approx(16.0, rel=0.06)
    assert polygon_area(room.outline) > 0  # counter-clockwise
    assert abs(polygon_area(hallway.outline)) == pytest.approx(40.0, rel=0.06)
    # the room's four walls are its wall lines, every room segment in one group
    assert len(room.wall_lines) == 4
    assert np.all(m.wall_groups[5:] != NO_WALL_GROUP)
    assert len(set(m.wall_groups[[5, 6, 7]])) == 3
    assert m.wall_groups[8] == m.wall_groups[9]
    # one doorway between them, 0.9 m wide, centred in the door
    doors = [d for d in result.doorways if set(d.regions) == {hallway.id, room.id}]
    assert len(doors) == 1
    assert doors[0].width == pytest.approx(0.9, abs=0.15)
    assert doors[0].centre[0] == pytest.approx(9.95, abs=0.15)
    assert with_path or any("no robot path" in note for note in result.notes)


def test_every_free_cell_in_a_region() -> None:
    grid, seg_map, path = corridor_and_room()
    cells = find_regions(grid, seg_map, path).cells
    assert np.all(cells[grid.free] != NO_REGION)
    assert np.all(cells[~grid.free] == NO_REGION)


def test_far_segment_is_counted_not_dropped() -> None:
    grid, seg_map, path = corridor_and_room()
    far = seg_map.from_arrays(np.vstack([seg_map.starts, [[18.0, 6.0]]]),
                              np.vstack([seg_map.ends, [[19.0, 6.5]]]),
                              hallways=np.full(len(seg_map) + 1, -1))
    result = find_regions(grid, far, path)
    assert result.unassigned == 1
    assert result.seg_map.regions[-1] == NO_REGION
    assert any("1 of 11 segment(s) lie in no region" in note for note in result.notes)


def test_wide_corridor_is_a_hallway() -> None:
    from tests.regions.world import grid_of  # noqa: PLC0415

    grid = grid_of([(0.0, 0.0, 40.0, 6.0)], (41.0, 7.0))
    starts = np.array([[0, 0], [0, 6], [0, 0], [40, 0]], dtype=float)
    ends = np.array([[40, 0], [40, 6], [0, 6], [40, 6]], dtype=float)
    seg_map = seg_map_of(starts, ends)
    result = find_regions(grid, seg_map, None, RegionParams())
    assert [r.kind for r in result.regions.values()] == ["hallway"]
    assert result.seg_map.frames[0].width == pytest.approx(6.0, abs=0.05)


def seg_map_of(starts: np.ndarray, ends: np.ndarray):
    from romap.segment_map import SegmentMap  # noqa: PLC0415

    return SegmentMap.from_arrays(starts, ends, hallways=np.full(len(starts), -1))


def test_run_lengths() -> None:
    mask = np.array([[1, 1, 0, 1, 1, 1, 0], [0, 1, 1, 1, 1, 0, 1]], dtype=bool)
    assert run_lengths(mask, 1).tolist() == [[2, 2, 0, 3, 3, 3, 0], [0, 4, 4, 4, 4, 0, 1]]
    assert run_lengths(mask, 0).tolist() == [[1, 2, 0, 2, 2, 1, 0], [0, 2, 1, 2, 2, 0, 1]]


def test_one_segment_and_a_standing_robot() -> None:
    grid, seg_map, _ = corridor_and_room()
    one = seg_map.subset([7])  # the room's far wall alone
    standing = np.tile([[10.0, 1.0]], (50, 1))
    result = find_regions(grid, one, standing)
    assert len(result.seg_map) == 1
    assert result.unassigned == 0
    assert result.seg_map.regions[0] in result.regions
    assert any("the robot moved 0.0 m" in note for note in result.notes)


def test_grid_without_free_cells() -> None:
    from romap.grids.occupancy import OccupancyGrid  # noqa: PLC0415

    grid, seg_map, path = corridor_and_room()
    empty = OccupancyGrid(np.full(grid.shape, -1, dtype=np.int8), grid.resolution, grid.origin)
    result = find_regions(empty, seg_map, path)
    # the hallway still comes from the path and its walls, its outline from its box; the
    # room's walls beyond the box have no free cell to belong to: counted, not dropped
    (hallway,) = result.regions.values()
    assert hallway.kind == "hallway"
    assert abs(polygon_area(hallway.outline)) == pytest.approx(40.0, rel=0.05)
    assert result.seg_map.regions.tolist()[5:8] == [NO_REGION] * 3
    assert result.unassigned == 3
