"""Hallway geometry: axis, centre line and the side of each segment."""

from romap.hallways.frames import assign_hallway_frames, estimate_frame

__all__ = ["assign_hallway_frames", "estimate_frame"]
