"""ROS map_server maps: a YAML file naming an image, with resolution, origin and thresholds.

The keys are those of the ROS 1 ``map_server`` and ROS 2 ``nav2_map_server``::

    image: map.pgm            # relative to the YAML file, or absolute
    resolution: 0.05          # metres per pixel
    origin: [-10.0, -5.0, 0.0]  # x, y of the image's bottom-left corner (m), yaw (rad)
    negate: 0
    occupied_thresh: 0.65
    free_thresh: 0.196
    mode: trinary             # optional: trinary (default), scale or raw

``image`` and ``resolution`` are required; the others default to what ``map_saver`` writes. A
rotated map (yaw other than 0) is refused: like most of ROS, romap does not rotate grids.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

from romap.errors import InputError
from romap.grids.image import Thresholds, check_resolution, check_thresholds, image_grid
from romap.grids.occupancy import OccupancyGrid

#: Keys read from the YAML file (others, such as ``elevation_image``, are ignored).
KNOWN_KEYS = ("image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh",
              "mode")


#: A map_server YAML file is a few lines; PyYAML's time grows faster than linearly with flow
#: nesting (2,000 unclosed "{" took more than 10 s, 500 overflowed the stack), so bound both.
MAX_YAML_BYTES = 1 << 20
MAX_YAML_NESTING = 32


def _check_yaml_shape(path: Path, text: str) -> None:
    """Refuse, in linear time, YAML text too long or nested too deeply to be a map_server file."""
    if len(text) > MAX_YAML_BYTES:
        raise InputError(path, f"a map_server YAML file of {len(text)} characters (romap reads "
                         f"at most {MAX_YAML_BYTES})")
    depth = 0
    for char in text:
        if char in "[{":
            depth += 1
            if depth > MAX_YAML_NESTING:
                raise InputError(path, f"not valid YAML for a map: brackets nested more than "
                                 f"{MAX_YAML_NESTING} deep")
        elif char in "]}":
            depth = max(depth - 1, 0)


def _load_yaml(path: Path) -> dict[str, Any]:
    try:
        import yaml  # noqa: PLC0415
    except ImportError:
        msg = "reading map_server YAML files needs PyYAML: pip install 'romap[grids]'"
        raise InputError(path, msg) from None
    from romap.io.atomic import read_text  # noqa: PLC0415

    text = read_text(path)
    _check_yaml_shape(path, text)
    try:
        doc = yaml.safe_load(text)
    except RecursionError:  # block nesting deeper than Python's stack (PyYAML recurses)
        raise InputError(path, "not valid YAML: nested too deeply") from None
    except yaml.YAMLError as err:
        mark = getattr(err, "problem_mark", None)
        line = None if mark is None else mark.line + 1
        problem = getattr(err, "problem", None) or "not valid YAML"
        raise InputError(path, f"not valid YAML: {problem}", line) from None
    if not isinstance(doc, dict):
        raise InputError(path, "expected a YAML mapping with keys image, resolution, origin, ...")
    return doc


def _number(path: Path, doc: dict[str, Any], key: str, default: float) -> float:
    value = doc.get(key, default)
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
        raise InputError(path, f"key {key!r}: expected a number, got {value!r}")
    return float(value)


def _origin(path: Path, doc: dict[str, Any]) -> tuple[float, float]:
    origin = doc.get("origin", [0.0, 0.0, 0.0])
    ok = isinstance(origin, list) and len(origin) in (2, 3) and all(
        isinstance(v, int | float) and not isinstance(v, bool) and math.isfinite(v)
        for v in origin)
    if not ok:
        raise InputError(path, f"key 'origin': expected [x, y, yaw] in metres and radians, "
                         f"got {origin!r}")
    if len(origin) == 3 and abs(float(origin[2])) > 1e-9:
        raise InputError(path, f"key 'origin': yaw {origin[2]} is not 0; rotated maps are not "
                         "supported (save the map unrotated)")
    return float(origin[0]), float(origin[1])


def _thresholds(path: Path, doc: dict[str, Any]) -> Thresholds:
    negate = doc.get("negate", 0)
    if negate not in (0, 1, True, False):
        raise InputError(path, f"key 'negate': expected 0 or 1, got {negate!r}")
    mode = doc.get("mode", "trinary")
    if not isinstance(mode, str):
        raise InputError(path, f"key 'mode': expected trinary, scale or raw, got {mode!r}")
    default = Thresholds()
    t = Thresholds(occupied=_number(path, doc, "occupied_thresh", default.occupied),
                   free=_number(path, doc, "free_thresh", default.free),
                   negate=bool(negate), mode=mode.lower())
    check_thresholds(path, t)
    return t


def read_map_server(path: str | Path) -> OccupancyGrid:
    """The occupancy grid of a map_server YAML file (see the module docstring)."""
    p = Path(path)
    doc = _load_yaml(p)
    for key in ("image", "resolution"):
        if key not in doc:
            raise InputError(p, f"missing key {key!r} (a map_server map names its image and "
                             "resolution)")
    image = doc["image"]
    if not isinstance(image, str) or not image.strip():
        raise InputError(p, f"key 'image': expected a file name, got {image!r}")
    resolution = check_resolution(p, doc["resolution"])
    image_path = Path(image).expanduser()
    if not image_path.is_absolute():
        image_path = p.parent / image_path
    if not image_path.is_file():
        raise InputError(p, f"key 'image': no such image file {image_path}")
    return image_grid(image_path, resolution, _origin(p, doc), _thresholds(p, doc))
