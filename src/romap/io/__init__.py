"""Readers and writers of segment maps and robot logs.

:func:`read_map` and :func:`write_map` pick the format from the extension: ``.map`` (the paper's
text format), ``.json`` (romap map document) or ``.csv`` (one row per segment).
"""

from romap.io.csv_format import read_csv_map, write_csv_map
from romap.io.formats import MAP_FORMATS, read_map, write_map
from romap.io.json_format import read_json_map, write_json_map
from romap.io.paper_format import read_paper_map, write_paper_map

__all__ = [
    "MAP_FORMATS",
    "read_csv_map",
    "read_json_map",
    "read_map",
    "read_paper_map",
    "write_csv_map",
    "write_json_map",
    "write_map",
    "write_paper_map",
]
