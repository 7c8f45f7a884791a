"""How each label is drawn, after the paper's Figure 1: walls dashed, doors solid, others thin."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

from romap.labels import UNLABELLED, Label


@dataclass(frozen=True)
class LineStyle:
    """Matplotlib line properties for one label."""

    name: str
    color: str
    linestyle: Literal["solid"] | tuple[float, tuple[float, float]]
    linewidth: float


#: Style per label value (``UNLABELLED`` included). Doors are thick red so they stand out.
LABEL_STYLES: dict[int, LineStyle] = {
    int(Label.WALL): LineStyle("Wall", "black", (0.0, (5.0, 2.5)), 1.6),
    int(Label.DOOR): LineStyle("Door", "#d62728", "solid", 3.0),
    int(Label.OTHER): LineStyle("Other", "#2ca02c", "solid", 1.0),
    UNLABELLED: LineStyle("unlabelled", "#7f7f7f", "solid", 1.0),
}

#: Marker drawn around a segment whose predicted label differs from its true label.
MISTAKE_COLOR = "#ff7f0e"
MISTAKE_STYLE = {"marker": "o", "s": 140.0, "facecolors": "none", "edgecolors": MISTAKE_COLOR,
                 "linewidths": 1.6, "zorder": 5}

#: Figure geometry in inches: the fixed scale (per metre), width limits, margins, panel overhead.
#: Every panel is drawn at INCHES_PER_METRE (60 px per metre in a PNG); a hallway longer than
#: MAX_FIGURE_WIDTH allows is split into rows along its axis instead of being squeezed.
INCHES_PER_METRE = 0.4
MAX_FIGURE_WIDTH = 15.0
MIN_FIGURE_WIDTH = 6.0
LEFT_MARGIN, RIGHT_MARGIN = 0.75, 0.25
PANEL_OVERHEAD = 0.8  # title above, tick labels and axis label below each panel
HEADER_HEIGHT = 0.65  # figure title, and the legend on its own line below it
MIN_PANEL_HEIGHT = 0.6
MAX_PANEL_HEIGHT = 8.0  # a hallway (or room) deeper than this shrinks the common scale
#: Padding around the segments of a panel (metres).
PANEL_PADDING = 0.6

#: Endpoint dots, so that one can see where each segment ends (walls are dashed).
ENDPOINT_SIZE = 5.0
#: Overlap of consecutive rows of a long hallway (metres), so no segment is lost at a cut.
ROW_OVERLAP = 1.0
#: The tallest figure drawn (inches); larger ones are refused with advice (memory stays bounded).
MAX_FIGURE_HEIGHT = 150.0
