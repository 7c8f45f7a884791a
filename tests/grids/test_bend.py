"""Bent floor plans: the corridor follows an arc, lengths along it kept, truth bent with it."""

import numpy as np
import pytest

from romap.errors import RomapError
from romap.grids.bend import bend_plan
from romap.grids.floorplan import generate_floorplan


def test_the_corridor_centre_line_goes_onto_the_arc_with_its_length() -> None:
    flat = generate_floorplan("offices", 4)
    bent = bend_plan(flat, 60.0)
    length = flat.world.parameters["corridor_length"]
    radius = length / np.deg2rad(60.0)
    path = bent.world.trajectory[:, 1:3]
    # y = 0 goes onto the circle of the radius about (0, R); x is the arc length.
    assert np.allclose(np.hypot(path[:, 0], path[:, 1] - radius), radius)
    arc = np.hypot(*np.diff(path, axis=0).T).sum()
    straight = np.hypot(*np.diff(flat.world.trajectory[:, 1:3], axis=0).T).sum()
    assert arc == pytest.approx(straight, rel=1e-3)
    # The heading follows the arc: it turns by x / R.
    x = flat.world.trajectory[:, 1]
    assert np.allclose(np.cos(bent.world.trajectory[:-1, 3]), np.cos(x[:-1] / radius), atol=0.02)


def test_distances_from_the_corridor_axis_are_kept() -> None:
    flat = generate_floorplan("offices", 4)
    bent = bend_plan(flat, 45.0)
    radius = flat.world.parameters["corridor_length"] / np.deg2rad(45.0)
    for before, after in zip(flat.regions, bent.regions, strict=True):
        y = before.outline[:, 1]
        rho = np.hypot(after.outline[:, 0], after.outline[:, 1] - radius)
        assert np.allclose(np.sort(radius - rho)[[0, -1]], [y.min(), y.max()])
    centres = np.array([d.centre for d in bent.doorways])
    flat_y = np.array([d.centre[1] for d in flat.doorways])
    assert np.allclose(radius - np.hypot(centres[:, 0], centres[:, 1] - radius), flat_y)


def test_a_curved_style_is_seeded_and_too_tight_a_bend_is_refused() -> None:
    a, b = generate_floorplan("curved", 2), generate_floorplan("curved", 2)
    assert a.world.parameters["bend_deg"] == b.world.parameters["bend_deg"] > 0
    assert [w.points.tolist() for w in a.world.walls] == [w.points.tolist() for w in b.world.walls]
    with pytest.raises(RomapError, match="too tight"):
        bend_plan(generate_floorplan("offices", 4), 720.0)
