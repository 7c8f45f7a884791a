"""Hallway geometry: axis, centre line and the side of each segment.

:mod:`~romap.hallways.frames` estimates a hallway's frame from its segments alone (the paper's
maps); :mod:`~romap.hallways.trajectory` and :mod:`~romap.hallways.detect` find hallways in a
building-scale map from the robot's straight runs and the walls beside them.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from romap._lazy import lazy_exports

if TYPE_CHECKING:
    from romap.hallways.detect import Hallway, HallwayParams, assign_hallways, detect_hallways
    from romap.hallways.frames import assign_hallway_frames, estimate_frame
    from romap.hallways.trajectory import StraightRun, TrajectoryParams, straight_runs

#: Public names and their modules, imported on first use (see :mod:`romap._lazy`).
_EXPORTS = {
    "Hallway": "romap.hallways.detect",
    "HallwayParams": "romap.hallways.detect",
    "StraightRun": "romap.hallways.trajectory",
    "TrajectoryParams": "romap.hallways.trajectory",
    "assign_hallway_frames": "romap.hallways.frames",
    "assign_hallways": "romap.hallways.detect",
    "detect_hallways": "romap.hallways.detect",
    "estimate_frame": "romap.hallways.frames",
    "straight_runs": "romap.hallways.trajectory",
}
__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)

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
