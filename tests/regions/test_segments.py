"""Wall lines of a room: how many per direction, and walls off the room's two directions."""

from __future__ import annotations

import numpy as np

from romap.regions import RegionParams
from romap.regions.segments import room_wall_lines
from romap.segment_map import NO_WALL_GROUP, SegmentMap


def _room(extra: list[tuple[tuple[float, float], tuple[float, float]]]) -> SegmentMap:
    """A 6 x 4 m room's four walls (0-3) and the ``extra`` segments after them."""
    walls = [((0, 0), (6, 0)), ((6, 0), (6, 4)), ((6, 4), (0, 4)), ((0, 4), (0, 0))]
    pairs = walls + extra
    starts = np.array([a for a, _ in pairs], dtype=float)
    ends = np.array([b for _, b in pairs], dtype=float)
    return SegmentMap.from_arrays(starts, ends, hallways=np.full(len(pairs), -1))


def _lines(seg_map: SegmentMap, **changes) -> tuple[list, np.ndarray]:
    return room_wall_lines(seg_map, np.arange(len(seg_map)), RegionParams(**changes))


def test_two_lines_per_direction_by_default() -> None:
    seg_map = _room([((1, 2), (3, 2))])  # a 2 m partition wall in the middle, parallel to x
    lines, groups = _lines(seg_map)
    assert len(lines) == 4
    assert groups[4] == NO_WALL_GROUP
    assert len(set(groups[:4].tolist())) == 4


def test_every_long_enough_cluster_with_no_limit() -> None:
    seg_map = _room([((1, 2), (3, 2)), ((4, 1), (4.5, 1))])  # 2 m line; 0.5 m piece: too short
    lines, groups = _lines(seg_map, wall_lines_per_direction=None, min_wall_length=1.0)
    assert len(lines) == 5
    assert groups[4] not in groups[:4]
    assert groups[5] == NO_WALL_GROUP
    (x0, y0), (x1, y1) = lines[groups[4]]
    assert np.allclose(sorted([x0, x1]), [1, 3]) and np.allclose([y0, y1], 2)


def test_a_short_wall_piece_is_a_line_from_half_a_metre() -> None:
    seg_map = _room([((6.0, 1.0), (6.0, 1.6))])  # 0.6 m back-wall piece, nothing beside it
    seg_map = seg_map.subset(np.array([0, 2, 4]))  # a glimpse: two long walls and the piece
    lines, groups = _lines(seg_map)
    assert len(lines) == 3 and groups[2] == 2
    assert _lines(seg_map, min_wall_length=1.0)[1][2] == NO_WALL_GROUP


def test_a_slanted_wall_gets_its_own_direction() -> None:
    slant = 0.5 * np.array([np.cos(np.pi / 6), np.sin(np.pi / 6)])  # 30 deg off, ~2 m long
    a, b = np.array([2.0, 1.0]) - 4 * slant, np.array([2.0, 1.0]) + 4 * slant
    seg_map = _room([(tuple(a), tuple(b))])
    assert _lines(seg_map)[1][4] == NO_WALL_GROUP
    lines, groups = _lines(seg_map, extra_wall_directions=True)
    assert len(lines) == 5 and groups[4] == 4
    d = np.subtract(*lines[4][::-1])
    assert abs(abs(d @ slant) / np.hypot(*d) / np.hypot(*slant) - 1) < 1e-9
