"""romap: relational object maps from 2-D laser scans.

Line segments of a hallway map are labelled Wall, Door or Other by a relational
Markov network with label-dependent cliques (Limketkai, Liao, Fox, IJCAI 2005).
"""

from romap.errors import InputError, RomapError
from romap.labels import Label
from romap.segment_map import HallwayFrame, SegmentMap

__version__ = "0.1.0"

__all__ = ["HallwayFrame", "InputError", "Label", "RomapError", "SegmentMap", "__version__"]
