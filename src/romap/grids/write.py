"""Writing an occupancy grid as a ROS map_server map: ``NAME.pgm`` (P5) and ``NAME.yaml``.

Cells are written as ``map_saver`` does in trinary mode: free 254, occupied 0, unknown 205,
image row 0 at the top; the YAML names the image relative to itself. Both files are written
atomically.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from romap.grids.occupancy import FREE, OCCUPIED, OccupancyGrid
from romap.io.atomic import atomic_write_bytes, atomic_write_text

#: Pixel values of free, occupied and unknown cells (map_saver's).
FREE_PIXEL, OCCUPIED_PIXEL, UNKNOWN_PIXEL = 254, 0, 205


def grid_pixels(grid: OccupancyGrid) -> np.ndarray:
    """(H, W) uint8 image of the grid, row 0 at the top."""
    img = np.full(grid.shape, UNKNOWN_PIXEL, dtype=np.uint8)
    img[grid.cells == FREE] = FREE_PIXEL
    img[grid.cells == OCCUPIED] = OCCUPIED_PIXEL
    return img[::-1]


def write_map_server(grid: OccupancyGrid, yaml_path: str | Path) -> Path:
    """Write ``yaml_path`` and the PGM beside it (same stem); returns the YAML path."""
    target = Path(yaml_path)
    image = target.with_suffix(".pgm")
    img = grid_pixels(grid)
    h, w = img.shape
    atomic_write_bytes(image, f"P5\n{w} {h}\n255\n".encode() + img.tobytes())
    x, y = grid.origin
    atomic_write_text(target, (f"image: {image.name}\nmode: trinary\n"
                               f"resolution: {grid.resolution!r}\norigin: [{x!r}, {y!r}, 0.0]\n"
                               "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n"))
    return target
