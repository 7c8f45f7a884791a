"""Pictures of labelled segment maps (PNG, SVG, PDF), drawn like the paper's Figure 1.

Uses matplotlib's object API with no pyplot, so no window is ever opened and no global backend
is touched.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

from romap._lazy import lazy_exports
from romap.picture_names import PICTURE_FORMATS, picture_format
from romap.plot.pages import page_maps, page_path
from romap.plot.save import save_figure

if TYPE_CHECKING:
    from romap.plot.hallways import draw_segments, legend_handles, map_figure
    from romap.plot.style import LABEL_STYLES
    from romap.segment_map import SegmentMap

#: Names whose modules import matplotlib or numpy, imported on first use (:mod:`romap._lazy`).
_EXPORTS = {
    "LABEL_STYLES": "romap.plot.style",
    "draw_segments": "romap.plot.hallways",
    "legend_handles": "romap.plot.hallways",
    "map_figure": "romap.plot.hallways",
}
__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)


def plot_map(seg_map: SegmentMap, path: str | Path, *, title: str | None = None,
             show_truth: bool = True, show_prediction: bool = True,
             confidence_alpha: bool = False) -> list[Path]:
    """Draw ``seg_map`` (see :func:`map_figure`) and save it to ``path`` (.png, .svg or .pdf).

    A map of more than :data:`~romap.plot.pages.HALLWAYS_PER_PAGE` hallways is drawn on pages
    (``path``, then ``STEM.p2.EXT``, ...), so no picture grows without bound. Returns the files
    written."""
    from romap.plot.hallways import map_figure  # noqa: PLC0415  (matplotlib on demand)

    picture_format(path)  # fail on a bad extension before drawing
    pages = page_maps(seg_map)
    written = []
    for k, page in enumerate(pages, start=1):
        page_title = title
        if len(pages) > 1:
            page_title = f"{title or seg_map.source or 'map'} (page {k} of {len(pages)})"
        fig = map_figure(page, title=page_title, show_truth=show_truth,
                         show_prediction=show_prediction, confidence_alpha=confidence_alpha)
        save_figure(fig, page_path(path, k))
        written.append(page_path(path, k))
    return written


__all__ = ["LABEL_STYLES", "PICTURE_FORMATS", "draw_segments", "legend_handles", "map_figure",
           "picture_format", "plot_map", "save_figure"]
