"""The picture of a grid map: the grid itself, its regions with id and kind, the doorways, and
every segment in its label's colour (Wall black, Door red, Other green, unlabelled grey).

Rendered off-screen and written atomically (PNG, SVG or PDF by extension).
"""

from __future__ import annotations

import io
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.collections import LineCollection
from matplotlib.colors import ListedColormap
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Patch

from romap.errors import InputError
from romap.grids.occupancy import FREE, OCCUPIED
from romap.io.atomic import atomic_write_bytes
from romap.labels import Label

if TYPE_CHECKING:
    from romap.grids.mapping import GridMap

SEGMENT_COLOURS = {int(Label.WALL): "black", int(Label.DOOR): "red", int(Label.OTHER): "green"}
UNLABELLED_COLOUR = "0.55"
KIND_COLOURS = {"hallway": "tab:blue", "room": "tab:orange", "hall": "tab:purple"}
_FORMATS = (".png", ".svg", ".pdf")
#: Figure width in inches per metre of map, and the figure's largest side (inches).
_INCH_PER_M, _MAX_INCHES = 0.25, 40.0


def _tints(n: int) -> ListedColormap:
    """``n`` distinct light colours, so neighbouring regions can be told apart."""
    from matplotlib import colormaps  # noqa: PLC0415

    base = colormaps["tab20"](np.arange(20) % 20)
    base[:, 3] = 0.45
    return ListedColormap(base[np.arange(max(n, 1)) * 7 % 20])


def plot_grid_map(found: GridMap, path: str | Path, *, title: str = "") -> None:
    """Draw ``found`` (see the module docstring) to ``path``."""
    suffix = Path(path).suffix.lower()
    if suffix not in _FORMATS:
        raise InputError(path, f"cannot write a picture with extension {suffix!r}, expected "
                         f"one of {', '.join(_FORMATS)}")
    grid, seg_map = found.grid, found.seg_map
    h, w = grid.shape
    x0, y0 = grid.origin
    extent = (x0, x0 + w * grid.resolution, y0, y0 + h * grid.resolution)
    width_m, height_m = extent[1] - extent[0], extent[3] - extent[2]
    scale = min(_INCH_PER_M, _MAX_INCHES / max(width_m, height_m))
    fig = Figure(figsize=(max(width_m * scale, 6.0), max(height_m * scale, 4.0) + 1.0))
    ax = fig.add_subplot()
    shade = np.where(grid.cells == OCCUPIED, 0.0, np.where(grid.cells == FREE, 1.0, 0.8))
    ax.imshow(shade, origin="lower", extent=extent, cmap="gray", vmin=0, vmax=1,
              interpolation="nearest")
    ids = sorted(seg_map.region_table)
    if ids:
        lookup = {rid: k for k, rid in enumerate(ids)}
        index = np.vectorize(lambda r: lookup.get(int(r), -1))(found.cells)
        ax.imshow(np.ma.masked_less(index, 0), origin="lower", extent=extent,
                  cmap=_tints(len(ids)), vmin=0, vmax=max(len(ids) - 1, 1),
                  interpolation="nearest")
    for rid in ids:
        region = seg_map.region_table[rid]
        outline = np.asarray(region.outline, float)
        if len(outline) < 3:
            continue
        closed = np.vstack([outline, outline[:1]])
        colour = KIND_COLOURS.get(region.kind, "0.3")
        ax.plot(closed[:, 0], closed[:, 1], "-", color=colour, lw=0.8)
        cx, cy = outline.mean(axis=0)
        ax.text(cx, cy, f"{rid} {region.kind}", color=colour, fontsize=7, ha="center",
                va="center", fontweight="bold")
    colours = [SEGMENT_COLOURS.get(int(lab), UNLABELLED_COLOUR) for lab in seg_map.labels]
    ax.add_collection(LineCollection(list(np.stack([seg_map.starts, seg_map.ends], axis=1)),
                                     colors=colours, linewidths=1.2))
    if found.doorways:
        centres = np.array([d.centre for d in found.doorways])
        ax.plot(centres[:, 0], centres[:, 1], "D", ms=5, mfc="gold", mec="black", mew=0.6)
    handles = [Line2D([], [], color=c, lw=2, label=lab.name.title())
               for lab, c in ((Label.WALL, "black"), (Label.DOOR, "red"),
                              (Label.OTHER, "green"))]
    handles.append(Line2D([], [], color=UNLABELLED_COLOUR, lw=2, label="unlabelled"))
    handles += [Patch(fc="none", ec=c, label=k) for k, c in KIND_COLOURS.items()]
    handles.append(Line2D([], [], ls="", marker="D", mfc="gold", mec="black", label="doorway"))
    handles += [Patch(fc=str(v), ec="0.5", label=k) for k, v in
                (("occupied", 0.0), ("free", 1.0), ("unknown", 0.8))]
    ax.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=6,
              fontsize=8, frameon=False)
    ax.set_xlim(extent[0], extent[1])
    ax.set_ylim(extent[2], extent[3])
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    if title:
        ax.set_title(title)
    FigureCanvasAgg(fig)
    buffer = io.BytesIO()
    fig.savefig(buffer, format=suffix[1:], dpi=110, bbox_inches="tight")
    atomic_write_bytes(path, buffer.getvalue())
