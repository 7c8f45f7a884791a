"""The simulator's CARMEN writer now lives in :mod:`romap.io.carmen_writer` (also used by
``romap align``); re-exported here so that existing imports keep working."""

from romap.io.carmen_writer import HOST, flaser_compatible, format_carmen, write_carmen

__all__ = ["HOST", "flaser_compatible", "format_carmen", "write_carmen"]
