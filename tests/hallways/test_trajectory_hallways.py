"""Hallways from straight runs and walls: frames, widths, sides, membership, duplicates."""

from __future__ import annotations

import numpy as np

from romap.hallways.detect import HallwayParams, assign_hallways, detect_hallways
from romap.segment_map import LEFT, NO_HALLWAY, RIGHT, SegmentMap
from tests.hallways.test_trajectory import polyline


def map_of(rows) -> SegmentMap:
    rows = np.asarray(rows, float)
    return SegmentMap.from_arrays(rows[:, :2], rows[:, 2:], hallways=np.full(len(rows),
                                                                             NO_HALLWAY))


def corridor_rows(angle: float = 0.0, width: float = 2.0, length: float = 20.0) -> np.ndarray:
    """Walls of a corridor along direction ``angle`` with wall pieces and a recessed door."""
    h = 0.5 * width
    local = np.array([
        [0, -h, 9, -h], [9.9, -h, length, -h],          # right wall with a door opening
        [0, h, 8, h], [8, h + 0.1, 8.9, h + 0.1], [8.9, h, length, h],  # left, door recessed
        [9.0, -h - 0.12, 9.9, -h - 0.12],                # right door
        [12, 0.2, 12.5, -0.2],                           # clutter in the middle
        [3, h + 2.5, 8, h + 2.5],                        # a wall far off to the left
    ])
    c, s = np.cos(angle), np.sin(angle)
    rot = np.array([[c, -s], [s, c]])
    return np.hstack([local[:, :2] @ rot.T, local[:, 2:] @ rot.T])


def rotate(points: np.ndarray, angle: float) -> np.ndarray:
    c, s = np.cos(angle), np.sin(angle)
    return points @ np.array([[c, -s], [s, c]]).T


def test_corridor_frame_width_and_sides() -> None:
    angle = 0.4
    seg_map = map_of(corridor_rows(angle))
    path = rotate(polyline((1, 0.2), (19, -0.1)), angle)
    hallways = detect_hallways(seg_map, path)
    assert len(hallways) == 1
    frame = hallways[0].frame
    assert abs(frame.width - 2.0) < 0.05
    axis = np.asarray(frame.axis)
    assert abs(axis @ [np.cos(angle), np.sin(angle)]) > np.cos(np.deg2rad(0.5))
    centre_v = rotate(np.asarray(frame.origin)[None], -angle)[0, 1]
    assert abs(centre_v) < 0.03
    out = assign_hallways(seg_map, hallways)
    assert out.hallway_ids == [0]
    assert out.frames[0] == frame
    local_v = rotate(out.midpoints, -angle)[:, 1]
    sign = 1 if axis @ [np.cos(angle), np.sin(angle)] > 0 else -1
    inside = out.hallways == 0
    np.testing.assert_array_equal(inside, [True] * 7 + [False])  # far wall stays out
    expected = np.where(sign * local_v > 0, LEFT, RIGHT)
    np.testing.assert_array_equal(out.sides[inside], expected[inside])
    assert out.sides[~inside][0] == 0


def test_room_is_no_hallway() -> None:
    room = [[0, -3, 20, -3], [0, 3, 20, 3]]  # walls 6 m apart
    assert detect_hallways(map_of(room), polyline((1, 0), (19, 0))) == []


def test_one_sided_is_no_hallway() -> None:
    assert detect_hallways(map_of([[0, 1, 20, 1]]), polyline((1, 0), (19, 0))) == []


def test_coverage_threshold() -> None:
    walls = [[0, 1, 20, 1], [0, -1, 4, -1]]  # right wall covers 3 m of an 18 m run: 17 %
    path = polyline((1, 0), (19, 0))
    assert detect_hallways(map_of(walls), path) == []
    assert len(detect_hallways(map_of(walls), path, HallwayParams(min_wall_coverage=0.15))) == 1


def test_junction_segment_goes_to_parallel_hallway() -> None:
    # An L of two corridors; the corner walls lie in both boxes.
    rows = [[-1, -1, 21, -1], [-1, 1, 19, 1],        # corridor along x
            [21, -1, 21, 20], [19, 1, 19, 20]]       # corridor along y
    seg_map = map_of(rows)
    path = polyline((0, 0), (20, 0), (20, 19))
    out = assign_hallways(seg_map, detect_hallways(seg_map, path))
    assert len(out.hallway_ids) == 2
    along_x = next(h for h in out.hallway_ids if abs(out.frames[h].axis[0]) > 0.9)
    np.testing.assert_array_equal(out.hallways == along_x, [True, True, False, False])


def test_corridor_driven_twice_far_apart_is_one_hallway() -> None:
    # Out along the left edge, back along the right edge (1.2 m apart): runs stay apart, but
    # the walls show one corridor.
    seg_map = map_of(corridor_rows(width=2.4))
    path = polyline((1, 0.6), (19, 0.6), (19.5, 0.0), (19, -0.6), (1, -0.6))
    hallways = detect_hallways(seg_map, path)
    assert len(hallways) == 1
    assert abs(hallways[0].frame.width - 2.4) < 0.05


def test_no_trajectory_no_hallways() -> None:
    seg_map = map_of(corridor_rows())
    assert detect_hallways(seg_map, np.zeros((0, 2))) == []
    out = assign_hallways(seg_map, [])
    assert np.all(out.hallways == NO_HALLWAY)
    assert out.frames == {}


def test_hallway_grows_while_both_walls_continue() -> None:
    rows = [[0, 1, 20, 1], [0, -1, 3.5, -1], [5, -1, 30, -1],  # right wall: 1.5 m opening
            [2, 0.9, 2.5, 0.9]]                                 # a segment near the far end
    seg_map = map_of(rows)
    path = polyline((6, 0), (16, 0))
    (hallway,) = detect_hallways(seg_map, path)
    axis_sign = np.sign(hallway.frame.axis[0])
    ends = sorted(float(hallway.frame.origin[0] + axis_sign * u) for u in hallway.extent)
    np.testing.assert_allclose(ends, [0.0, 20.0], atol=1e-6)  # right wall goes on alone
    out = assign_hallways(seg_map, [hallway])
    assert out.hallways[3] == 0
    narrow = detect_hallways(seg_map, path, HallwayParams(wall_gap=1.0))[0]
    ends = sorted(float(narrow.frame.origin[0] + axis_sign * u) for u in narrow.extent)
    np.testing.assert_allclose(ends, [5.0, 20.0], atol=1e-6)  # stops at the opening
