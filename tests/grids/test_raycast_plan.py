"""Ray-cast floor plans: the robot looks into the rooms, walls are solid, the truth follows."""

import numpy as np

from romap.grids.floorplan import generate_floorplan
from romap.grids.raycast_plan import raycast_plan, solid_walls, visiting_waypoints
from romap.labels import Label
from romap.sim.laser import Scanner
from romap.sim.world import Wall


def test_solid_walls_are_bands_of_the_wall_thickness() -> None:
    wall = Wall("w", np.array([[0.0, 0.0], [4.0, 0.0]]), Label.WALL)
    faces = solid_walls([wall], 0.2)
    assert len(faces) == 4
    assert np.allclose(faces[0].points, [[0.0, 0.1], [4.0, 0.1]])
    assert np.allclose(faces[1].points, [[0.0, -0.1], [4.0, -0.1]])
    assert np.allclose(faces[2].points, [[0.0, 0.1], [0.0, -0.1]])


def test_the_path_visits_every_room_behind_a_corridor_door() -> None:
    plan = generate_floorplan("offices", 5)
    corridor = {r.id for r in plan.regions if r.kind == "hallway"}
    points = visiting_waypoints(plan)
    for door in plan.doorways:
        if corridor & set(door.regions):
            assert np.min(np.hypot(*(points - np.asarray(door.centre)).T)) < 1e-9


def test_a_ray_cast_plan_sees_its_rooms_and_its_truth_lies_on_free_cells() -> None:
    plan = generate_floorplan("offices", 5)
    cast = raycast_plan(plan, seed=1, scanner=Scanner(beams=91, scan_spacing=1.0))
    grid = cast.grid
    assert np.all(grid.free[cast.truth >= 0])
    seen = set(np.unique(cast.truth[cast.truth >= 0]).tolist())
    reachable = {r for d in plan.doorways for r in d.regions}
    assert len(seen) >= 0.8 * len(reachable)
    assert grid.occupied.any() and (grid.cells == -1).any()   # walls hit, unseen space left
    again = raycast_plan(plan, seed=1, scanner=Scanner(beams=91, scan_spacing=1.0))
    assert np.array_equal(again.grid.cells, grid.cells)
