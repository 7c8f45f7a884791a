"""Parameters of region finding, every one with its unit and default."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from romap.hallways.detect import HallwayParams
from romap.hallways.trajectory import TrajectoryParams


def _wide_hallways() -> HallwayParams:
    return HallwayParams(max_width=8.0)


def _short_runs() -> TrajectoryParams:
    return TrajectoryParams(min_run_length=5.0)


@dataclass(frozen=True)
class RegionParams:
    """Parameters of :func:`romap.regions.find_regions` (metres, square metres, radians).

    Attributes:
        hallways: wall checks of corridor candidates (:class:`HallwayParams`); default as
            hallway detection but ``max_width`` 8 m, so wide corridors are hallways too.
        trajectory: straight runs of the robot's path (:class:`TrajectoryParams`); default
            ``min_run_length`` 5 m, so short corridors are found.
        min_aspect: a hallway is at least this many times as long as it is wide; squatter
            candidates are rooms or halls. Default 2.
        corridor_cell_margin: free cells up to this far outside a hallway's walls, reached
            from inside, belong to it before rooms grow (m). Default 0: rooms then grow
            through their doors up to the wall line, and recesses join the hallway after.
        door_width: openings narrower than this separate rooms (m). Default 1.1: the widest
            single doors of the shared maps (0.96 m) with some slack; wide double doors
            (1.25-2 m) do not split, so a room behind them joins the hall next to it.
        min_core_area: free areas wider than a door smaller than this seed no room (m²).
            Default 0.5.
        min_room_area: leftover free areas (no core) at least this big are rooms of their own,
            smaller ones join the nearest region (m²). Default 2.
        hall_area: rooms at least this big are halls (m²). Default 50.
        segment_reach: a segment belongs to the region of the free cells nearest to it within
            this distance (m). Default 1.0.
        wall_angle: segments within this angle of a wall line may belong to it (rad). 15°.
        wall_gap: gap along the offset axis that separates two wall lines of a room (m). 0.25.
        wall_offset: segments within this distance of a wall line belong to it (door recesses)
            (m). Default 0.6.
        min_wall_length: a room's wall line holds at least this much segment length (m). 0.5
            (chosen on simulated buildings 100-115, docs/extraction.md).
        wall_lines_per_direction: at most this many wall lines per direction of a room, the
            ones holding most length (None: all). Default 2.
        extra_wall_directions: also look for wall lines along long segments off the room's
            two dominant directions (bent or slanted walls). Default False.
    """

    hallways: HallwayParams = field(default_factory=_wide_hallways)
    trajectory: TrajectoryParams = field(default_factory=_short_runs)
    min_aspect: float = 2.0
    corridor_cell_margin: float = 0.0
    door_width: float = 1.1
    min_core_area: float = 0.5
    min_room_area: float = 2.0
    hall_area: float = 50.0
    segment_reach: float = 1.0
    wall_angle: float = float(np.deg2rad(15.0))
    wall_gap: float = 0.25
    wall_offset: float = 0.6
    min_wall_length: float = 0.5
    wall_lines_per_direction: int | None = 2
    extra_wall_directions: bool = False
