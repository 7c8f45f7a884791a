"""Floor plans scanned by the simulated laser and ray-cast into a grid: what a SLAM user gets.

A rendered plan (:mod:`romap.grids.render`) has every wall drawn on both faces and every room
fully free. A real map (slam_toolbox, GMapping) is ray-cast from the robot's scans: walls seen
from one side only, ragged unknown borders where beams ended, holes behind furniture, stray
hits. :func:`raycast_plan` makes such a grid from a plan with its truth:

* the robot drives the corridor (scans every 0.5 m, 181 beams over 180 degrees) and looks
  into every room and hall it can reach through a door from the corridor (``REACH`` m past
  the door, facing in, and back out);
* walls are solid: each wall line becomes the outline of a ``wall_thickness`` band, so a wall
  seen from both sides gives two faces, as in a real building;
* scans come from :func:`romap.sim.laser.simulate_scans` (range and pose noise, drop-outs) and
  are ray-cast by :func:`romap.grids.from_scans.rasterise_scans`, the code that makes the
  grids of the shared logs.

The truth is the plan's: per free cell of the ray-cast grid the true region whose interior
holds it, and the true doorways.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from romap.grids.floorplan import FloorPlan
from romap.grids.from_scans import RasterParams, rasterise_scans
from romap.grids.occupancy import OccupancyGrid
from romap.grids.render import truth_labels
from romap.sim.building import trajectory
from romap.sim.laser import Scanner, simulate_scans
from romap.sim.world import Wall, World

#: How far past a door (m) the robot drives into a room to look around.
REACH = 1.2
#: The scanner: 181 beams over 180 degrees (the shared logs' 1-degree FLASER) every 0.5 m.
SCANNER = Scanner(beams=181, scan_spacing=0.5)


@dataclass
class RaycastPlan:
    """A ray-cast grid of a plan with its truth: region per free cell, doorway centres."""

    grid: OccupancyGrid
    truth: np.ndarray
    doorways: np.ndarray
    path: np.ndarray


def solid_walls(walls: list[Wall], thickness: float) -> list[Wall]:
    """Each wall polyline as the two faces of a band ``thickness`` wide about it, closed by
    a cap at each end (the faces follow the polyline's bends)."""
    out = []
    for wall in walls:
        pts = np.asarray(wall.points, float)
        d = np.diff(pts, axis=0)
        n = np.stack([-d[:, 1], d[:, 0]], axis=1)
        n /= np.maximum(np.hypot(*n.T), 1e-12)[:, None]
        at_vertex = np.concatenate([n[:1], n[:-1] + n[1:], n[-1:]])
        at_vertex /= np.maximum(np.hypot(*at_vertex.T), 1e-12)[:, None]
        off = at_vertex * thickness / 2
        left, right = pts + off, pts - off
        out.append(Wall(f"{wall.id}-a", left, wall.label))
        out.append(Wall(f"{wall.id}-b", right, wall.label))
        out.append(Wall(f"{wall.id}-c0", np.array([left[0], right[0]]), wall.label))
        out.append(Wall(f"{wall.id}-c1", np.array([left[-1], right[-1]]), wall.label))
    return out


def _region_centroid(plan: FloorPlan, region: int) -> np.ndarray:
    return np.asarray(plan.regions[region].outline, float).mean(axis=0)


def visiting_waypoints(plan: FloorPlan) -> np.ndarray:
    """The corridor path with a detour into every region a corridor doorway leads to."""
    corridor_ids = {r.id for r in plan.regions if r.kind == "hallway"}
    path = np.asarray(plan.world.trajectory[:, 1:3], float)
    detours: dict[int, list[np.ndarray]] = {}
    for door in plan.doorways:
        a, b = door.regions
        if a not in corridor_ids and b not in corridor_ids:
            continue
        room = b if a in corridor_ids else a
        centre = np.asarray(door.centre, float)
        into = _region_centroid(plan, room) - centre
        into /= max(float(np.hypot(*into)), 1e-12)
        at = int(np.argmin(np.hypot(*(path - centre).T)))
        detours.setdefault(at, []).extend([centre, centre + REACH * into, centre, path[at]])
    points = []
    for k, p in enumerate(path):
        points.append(p)
        points += detours.get(k, [])
    return np.asarray(points)


def raycast_plan(plan: FloorPlan, seed: int = 0, resolution: float = 0.05,
                 scanner: Scanner | None = None) -> RaycastPlan:
    """Scan ``plan`` along :func:`visiting_waypoints` and ray-cast the log (see the module)."""
    w = plan.world
    waypoints = visiting_waypoints(plan)
    keep = np.concatenate([[True], np.hypot(*np.diff(waypoints, axis=0).T) > 1e-6])
    world = World(walls=solid_walls(w.walls, plan.wall_thickness), doors=w.doors,
                  clutter=w.clutter, trajectory=trajectory(waypoints[keep]), name=w.name,
                  style=w.style, seed=w.seed, parameters=w.parameters)
    sim = simulate_scans(world, scanner or SCANNER, seed=seed)
    grid = rasterise_scans(sim.log, RasterParams(resolution=resolution))
    doors = np.array([d.centre for d in plan.doorways], dtype=float).reshape(-1, 2)
    return RaycastPlan(grid, truth_labels(plan, grid), doors, sim.true_poses[:, :2])
