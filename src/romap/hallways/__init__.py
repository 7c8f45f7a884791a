"""Hallway geometry: axis, centre line and the side of each segment.

:mod:`~romap.hallways.frames` estimates a hallway's frame from its segments alone (the paper's
maps); :mod:`~romap.hallways.trajectory` and :mod:`~romap.hallways.detect` find hallways in a
building-scale map from the robot's straight runs and the walls beside them.
"""

from romap.hallways.detect import Hallway, HallwayParams, assign_hallways, detect_hallways
from romap.hallways.frames import assign_hallway_frames, estimate_frame
from romap.hallways.trajectory import StraightRun, TrajectoryParams, straight_runs

__all__ = [
    "Hallway",
    "HallwayParams",
    "StraightRun",
    "TrajectoryParams",
    "assign_hallway_frames",
    "assign_hallways",
    "detect_hallways",
    "estimate_frame",
    "straight_runs",
]
