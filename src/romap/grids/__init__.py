"""Occupancy grids: the free-space picture of a building that region finding works on."""

from romap.grids.occupancy import FREE, OCCUPIED, UNKNOWN, OccupancyGrid

__all__ = ["FREE", "OCCUPIED", "UNKNOWN", "OccupancyGrid"]
