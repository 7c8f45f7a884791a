"""One entry point for grid files: a map_server YAML or a bare PGM / PNG floor image."""

from __future__ import annotations

from pathlib import Path

from romap.errors import InputError
from romap.grids.image import IMAGE_SUFFIXES, image_grid
from romap.grids.map_server import read_map_server
from romap.grids.occupancy import OccupancyGrid

#: Suffixes of map_server YAML files.
YAML_SUFFIXES = (".yaml", ".yml")
#: Every suffix read as an occupancy grid (others are robot logs).
GRID_SUFFIXES = YAML_SUFFIXES + IMAGE_SUFFIXES


def is_grid_path(path: str | Path) -> bool:
    """True when ``path`` names an occupancy grid (by suffix), not a robot log."""
    return Path(path).suffix.lower() in GRID_SUFFIXES


def read_grid(path: str | Path, resolution: float | None = None) -> OccupancyGrid:
    """The occupancy grid of a map_server YAML file or of a bare image at ``resolution`` m/pixel
    (origin 0, 0 at the image's bottom-left corner).

    A YAML file carries its own resolution, so giving one as well is refused, as is a bare image
    without one.
    """
    p = Path(path)
    suffix = p.suffix.lower()
    if suffix in YAML_SUFFIXES:
        if resolution is not None:
            raise InputError(p, "a map_server YAML file gives its own resolution; drop "
                             "--resolution (it is for bare images)")
        return read_map_server(p)
    if suffix in IMAGE_SUFFIXES:
        if resolution is None:
            raise InputError(p, "a bare image needs its scale: give --resolution METRES (per "
                             "pixel), or use its map_server YAML file")
        return image_grid(p, resolution)
    raise InputError(p, f"not a grid file: expected one of {', '.join(GRID_SUFFIXES)}")
