"""Floor plans and their rendering: reproducible, truth regions cover the free space, doorways
sit in wall gaps, the robot's reach decides what is free, noise is seeded."""

import numpy as np
import pytest

from romap.errors import RomapError
from romap.grids import FREE, OCCUPIED, UNKNOWN, OccupancyGrid
from romap.grids.floorplan import PLAN_STYLES, generate_floorplan
from romap.grids.render import add_noise, render_floorplan, render_world, truth_labels
from romap.labels import Label
from romap.sim.world import Wall, World


@pytest.mark.parametrize("style", sorted(PLAN_STYLES))
def test_floorplans_are_seeded_and_their_truth_covers_the_free_space(style: str) -> None:
    plan = generate_floorplan(style, seed=3)
    again = generate_floorplan(style, seed=3)
    assert [r.outline.tolist() for r in plan.regions] == [r.outline.tolist() for r in again.regions]
    grid = render_floorplan(plan, resolution=0.05)
    labels = truth_labels(plan, grid)
    # Every free cell is in one true region except the door gaps in the walls.
    uncovered = grid.free & (labels < 0)
    gap_cells = sum(d.width * plan.wall_thickness for d in plan.doorways) / 0.05 ** 2
    assert uncovered.sum() <= 1.5 * gap_cells + 50
    # Every region is reached (its doors are open), and doorway centres lie in free gaps.
    assert set(np.unique(labels[labels >= 0])) == {r.id for r in plan.regions}
    rc = grid.cell_of(np.array([d.centre for d in plan.doorways]))
    assert np.all(grid.cells[rc[:, 0], rc[:, 1]] == FREE)


def test_rotation_turns_truth_with_the_walls() -> None:
    flat, turned = generate_floorplan("offices", 1), generate_floorplan("offices", 1, rotation=30)
    a = np.deg2rad(30)
    rot = np.array([[np.cos(a), -np.sin(a)], [np.sin(a), np.cos(a)]])
    assert np.allclose(turned.regions[2].outline, flat.regions[2].outline @ rot.T)
    assert np.allclose(turned.doorways[0].centre, rot @ np.asarray(flat.doorways[0].centre))
    with pytest.raises(RomapError, match="unknown floor-plan style"):
        generate_floorplan("castle")


def test_render_world_frees_only_what_the_robot_reaches() -> None:
    box = np.array([(0, 0), (4, 0), (4, 3), (0, 3), (0, 0)], float)
    closed = np.array([(6, 0), (8, 0), (8, 2), (6, 2), (6, 0)], float)  # nobody drove in
    world = World(walls=[Wall("a", box, Label.WALL), Wall("b", closed, Label.WALL)],
                  trajectory=np.array([[0.0, 1.0, 1.5, 0.0], [1.0, 3.0, 1.5, 0.0]]))
    grid = render_world(world, resolution=0.1, wall_thickness=0.2)
    inside = grid.cell_of(np.array([[2.0, 1.5], [7.0, 1.0], [2.0, 0.0]]))
    assert [int(grid.cells[r, c]) for r, c in inside] == [FREE, UNKNOWN, OCCUPIED]
    # Wall faces 0.1 m inside the 0.2 m-thick wall: free cells start at x = 0.1.
    row = grid.cells[inside[0, 0]]
    first_free = int(np.argmax(row == FREE))
    assert np.isclose(grid.centre_of(np.array([inside[0, 0], first_free]))[0], 0.15)


def test_noise_is_seeded_and_only_adds_occupied_cells() -> None:
    grid = render_floorplan(generate_floorplan("offices", 2))
    a, b = add_noise(grid, seed=5), add_noise(grid, seed=5)
    assert np.array_equal(a.cells, b.cells)
    changed = a.cells != grid.cells
    assert changed.any() and np.all(a.cells[changed] == OCCUPIED)
    assert np.all(grid.cells[changed] == FREE)
    assert isinstance(a, OccupancyGrid)
