"""Regions of a building: hallways, rooms and halls, every segment and free cell in one.

One finder for logs and occupancy grids: :func:`find_regions` takes the free space
(:class:`~romap.grids.OccupancyGrid`), the segment map and, when known, the robot's path.
"""

from romap.regions.doorways import Doorway
from romap.regions.find import RegionResult, find_regions
from romap.regions.params import RegionParams

__all__ = ["Doorway", "RegionParams", "RegionResult", "find_regions"]
