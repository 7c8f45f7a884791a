"""Readers and writers of segment maps and robot logs.

:func:`read_map` and :func:`write_map` pick the format from the extension: ``.map`` (the paper's
text format), ``.json`` (romap map document) or ``.csv`` (one row per segment).

Robot logs: :func:`read_log` picks the CARMEN or ROS bag reader from what the path is.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from romap._lazy import lazy_exports

if TYPE_CHECKING:
    from romap.io.carmen import read_carmen
    from romap.io.csv_format import read_csv_map, write_csv_map
    from romap.io.formats import MAP_FORMATS, read_map, write_map
    from romap.io.json_format import read_json_map, write_json_map
    from romap.io.logs import is_rosbag, read_log
    from romap.io.paper_format import read_paper_map, write_paper_map
    from romap.io.rosbag import read_rosbag
    from romap.io.trajectory import read_tum, write_tum

#: Public names and their modules, imported on first use (see :mod:`romap._lazy`).
_EXPORTS = {
    "MAP_FORMATS": "romap.io.formats",
    "is_rosbag": "romap.io.logs",
    "read_carmen": "romap.io.carmen",
    "read_csv_map": "romap.io.csv_format",
    "read_json_map": "romap.io.json_format",
    "read_log": "romap.io.logs",
    "read_map": "romap.io.formats",
    "read_paper_map": "romap.io.paper_format",
    "read_rosbag": "romap.io.rosbag",
    "read_tum": "romap.io.trajectory",
    "write_csv_map": "romap.io.csv_format",
    "write_json_map": "romap.io.json_format",
    "write_map": "romap.io.formats",
    "write_paper_map": "romap.io.paper_format",
    "write_tum": "romap.io.trajectory",
}
__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)

__all__ = [
    "MAP_FORMATS",
    "is_rosbag",
    "read_carmen",
    "read_csv_map",
    "read_json_map",
    "read_log",
    "read_map",
    "read_paper_map",
    "read_rosbag",
    "read_tum",
    "write_csv_map",
    "write_json_map",
    "write_map",
    "write_paper_map",
    "write_tum",
]
