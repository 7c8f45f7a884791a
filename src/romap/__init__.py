"""romap: relational object maps from 2-D laser scans.

Line segments of a hallway map are labelled Wall, Door or Other by a relational
Markov network with label-dependent cliques (Limketkai, Liao, Fox, IJCAI 2005).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from romap._lazy import lazy_exports

if TYPE_CHECKING:
    from romap.errors import InputError, RomapError
    from romap.labels import Label
    from romap.segment_map import HallwayFrame, SegmentMap

__version__ = "0.1.0"

#: Public names and the modules they come from, imported on first use (``romap --help`` needs
#: none of them, and they need numpy).
_EXPORTS = {
    "HallwayFrame": "romap.segment_map",
    "InputError": "romap.errors",
    "Label": "romap.labels",
    "RomapError": "romap.errors",
    "SegmentMap": "romap.segment_map",
}
__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)

__all__ = ["HallwayFrame", "InputError", "Label", "RomapError", "SegmentMap", "__version__"]
