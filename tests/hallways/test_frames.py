"""Hallway frames from geometry: on the paper's maps each side's walls lie on one line."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from romap.hallways.frames import estimate_frame, sides_in_frame
from romap.io.paper_format import read_paper_map
from romap.labels import Label
from romap.segment_map import LEFT, RIGHT


@pytest.mark.parametrize("env", ["a", "l", "n", "u"])
def test_walls_of_each_side_lie_near_one_line(segments_dir: Path, env: str) -> None:
    # 0.2 m allows the real 0.4 m step in the right wall of n.map L0.
    seg_map = read_paper_map(segments_dir / f"{env}.map")
    for h in seg_map.hallway_ids:
        hall = seg_map.hallway(h)
        frame = seg_map.frames[h]
        mids_v = frame.to_frame(hall.midpoints)[:, 1]
        side_offsets = []
        for side in (LEFT, RIGHT):
            walls = (hall.true_labels == Label.WALL) & (hall.sides == side)
            assert walls.sum() >= 3, f"{env} L{h}: too few walls on side {side}"
            weights = hall.lengths[walls]
            mean = np.average(mids_v[walls], weights=weights)
            spread = np.sqrt(np.average((mids_v[walls] - mean) ** 2, weights=weights))
            assert spread < 0.2, f"{env} L{h} side {side}: walls spread {spread:.3f} m"
            side_offsets.append(mean)
        width = side_offsets[0] - side_offsets[1]
        assert 1.2 < width < 3.0, f"{env} L{h}: implausible hallway width {width:.2f} m"
        assert frame.width == pytest.approx(width, abs=0.3)


def test_axis_ignores_short_perpendicular_clutter() -> None:
    rng = np.random.default_rng(0)
    angle = 0.4
    axis = np.array([np.cos(angle), np.sin(angle)])
    normal = np.array([-axis[1], axis[0]])
    starts, ends = [], []
    for side in (-1.0, 1.0):
        for u in np.arange(0.0, 20.0, 2.5):
            starts.append(u * axis + side * normal)
            ends.append((u + 2.0) * axis + side * normal)
    for _ in range(15):  # short perpendicular stubs
        u = rng.uniform(0, 20)
        starts.append(u * axis + 0.9 * normal)
        ends.append(u * axis + 0.6 * normal)
    frame = estimate_frame(np.array(starts), np.array(ends))
    assert abs(abs(np.dot(frame.axis, axis)) - 1.0) < 1e-6
    assert frame.width == pytest.approx(2.0, abs=1e-6)
    sides = sides_in_frame(frame, np.array(starts[:16]), np.array(ends[:16]))
    assert len(set(sides[:8])) == 1 and len(set(sides[8:])) == 1 and sides[0] != sides[8]


def test_single_wall_gets_a_frame() -> None:
    frame = estimate_frame(np.array([[0.0, 0.0], [3.0, 0.0]]), np.array([[2.0, 0.0], [5.0, 0.0]]))
    assert np.isfinite(frame.width) and frame.width > 0


@pytest.mark.parametrize("env", ["a", "n"])
def test_frames_move_with_the_map(segments_dir: Path, env: str) -> None:
    # Rotating and translating a hallway rotates and translates its frame; sides are unchanged.
    seg_map = read_paper_map(segments_dir / f"{env}.map")
    angle, shift = 1.1, np.array([3.0, -7.0])
    rot = np.array([[np.cos(angle), -np.sin(angle)], [np.sin(angle), np.cos(angle)]])
    for h in seg_map.hallway_ids:
        hall = seg_map.hallway(h)
        frame = seg_map.frames[h]
        moved = estimate_frame(hall.starts @ rot.T + shift, hall.ends @ rot.T + shift)
        axis = rot @ np.array(frame.axis)
        assert abs(np.dot(moved.axis, axis)) == pytest.approx(1.0, abs=1e-9)
        assert moved.width == pytest.approx(frame.width, abs=1e-9)
        # the centre line is the same line: the moved origin lies on it
        offset = (np.array(moved.origin) - (rot @ np.array(frame.origin) + shift)) @ np.array(
            [-axis[1], axis[0]])
        assert offset == pytest.approx(0.0, abs=1e-9)
        sides = sides_in_frame(moved, hall.starts @ rot.T + shift, hall.ends @ rot.T + shift)
        same = np.dot(moved.axis, axis) > 0
        np.testing.assert_array_equal(sides, hall.sides if same else -hall.sides)
