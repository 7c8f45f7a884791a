"""The simulator's building style: layout, truth, reproducibility, corridor scores."""

from __future__ import annotations

import numpy as np
import pytest

from romap.labels import Label
from romap.segment_map import SegmentMap
from romap.sim.generate import generate_world
from romap.sim.region_scores import corridor_scores


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_building_layout(seed: int) -> None:
    world = generate_world("building", seed=seed)
    widths = [h.frame.width for h in world.hallways]
    assert len(world.hallways) == 4
    assert max(widths) >= 5.0
    axes = np.array([h.frame.axis for h in world.hallways])
    # T junction (A, B perpendicular), L junction (A, C perpendicular), bend of 12-20 degrees
    assert abs(axes[0] @ axes[1]) < 1e-9 and abs(axes[0] @ axes[2]) < 1e-9
    bend = np.degrees(np.arccos(abs(axes[2] @ axes[3])))
    assert 12.0 <= bend <= 20.0
    states = [d.is_open for d in world.doors]
    assert sum(states) >= 2 and len(states) - sum(states) >= 2
    kinds = {c.kind for c in world.clutter}
    assert {"box", "furniture"} <= kinds
    surfaces = world.surfaces()
    assert set(np.unique(surfaces.labels)) == {int(Label.WALL), int(Label.DOOR),
                                              int(Label.OTHER)}
    assert len(surfaces) >= 150


def test_building_is_reproducible() -> None:
    a, b = generate_world("building", seed=5), generate_world("building", seed=5)
    np.testing.assert_array_equal(a.surfaces().starts, b.surfaces().starts)
    np.testing.assert_array_equal(a.trajectory, b.trajectory)
    c = generate_world("building", seed=6)
    assert len(c.surfaces()) != len(a.surfaces()) or not np.allclose(
        c.surfaces().starts[:5], a.surfaces().starts[:5])


def test_path_stays_inside_the_corridors_and_hall() -> None:
    world = generate_world("building", seed=0)
    surf = world.surfaces()
    xy = world.trajectory[:, 1:3]
    # no surface within 0.4 m of the robot's path (it never drives through a wall)
    from romap.sim.truth import point_segment_distance  # noqa: PLC0415

    dist, _ = point_segment_distance(xy[::5], surf.starts, surf.ends)
    assert dist.min() > 0.4


def _map_along(corridor, u0: float, u1: float) -> SegmentMap:
    f = corridor.frame
    origin, axis, normal = (np.asarray(v) for v in (f.origin, f.axis, f.normal))
    half = 0.5 * f.width
    starts = np.array([origin + u0 * axis + half * normal, origin + u0 * axis - half * normal])
    ends = np.array([origin + u1 * axis + half * normal, origin + u1 * axis - half * normal])
    seg_map = SegmentMap.from_arrays(starts, ends, hallways=[0, 0])
    seg_map.frames[0] = f
    return seg_map


def test_corridor_scores() -> None:
    world = generate_world("building", seed=0)
    a = world.hallways[0]
    whole = corridor_scores(_map_along(a, 0.0, a.length), world.hallways)
    assert (whole.present, whole.found, whole.spurious) == (4, 1, 0)
    short = corridor_scores(_map_along(a, 0.0, 0.3 * a.length), world.hallways)
    assert short.found == 0 and short.spurious == 0
