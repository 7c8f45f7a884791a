"""Floor images to occupancy grids: PGM (P2/P5, 8/16-bit) and PNG (grey, RGB, RGBA, palette).

Pixels become cells as the ROS map_server does it (:class:`Thresholds`): the shade of a pixel is
the mean of its colour channels scaled to [0, 1]; its occupancy is ``1 - shade`` (``shade`` when
``negate``); occupancy above ``occupied`` is OCCUPIED, below ``free`` is FREE, anything between is
UNKNOWN (modes ``trinary`` and ``scale``; ``scale`` also makes transparent pixels UNKNOWN). In
``raw`` mode the pixel value is the occupancy in percent (0-100, larger values unknown).

Image row 0 is the top of the picture; grid row 0 is the bottom (:mod:`romap.grids.occupancy`),
so rows are flipped on the way in. A bare image is placed with its bottom-left corner at the
origin: pixel (col, row) has its centre at ((col + 0.5) R, (H - 1 - row + 0.5) R).

PGM is parsed here (a trivial, strict format: header errors name the file); PNG is decoded with
Pillow (a dependency of matplotlib). Images larger than :data:`MAX_CELLS` are refused from their
header, before any pixel is decoded, so that memory stays bounded.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from romap.errors import InputError
from romap.grids.occupancy import FREE, OCCUPIED, UNKNOWN, OccupancyGrid

#: Largest image accepted, in pixels (8,000 x 8,000: 400 m square at 0.05 m per cell).
MAX_CELLS = 64_000_000
#: Rows converted at a time, so that the float work arrays stay small.
_ROW_BLOCK = 1024
#: Map modes of the ROS map_server.
MODES = ("trinary", "scale", "raw")
#: Image suffixes read as grids.
IMAGE_SUFFIXES = (".pgm", ".png")


@dataclass(frozen=True)
class Thresholds:
    """How pixels become cells (the map_server's ``occupied_thresh``, ``free_thresh``,
    ``negate`` and ``mode``; defaults are those ``map_saver`` writes)."""

    occupied: float = 0.65
    free: float = 0.196
    negate: bool = False
    mode: str = "trinary"


@dataclass(frozen=True)
class Pixels:
    """Decoded image: (H, W, C) integer samples (image row 0 at the top), their maximum value,
    and whether the last channel is alpha."""

    samples: np.ndarray
    max_value: int
    alpha: bool


def _check_size(path: Path, width: int, height: int) -> None:
    if width <= 0 or height <= 0:
        raise InputError(path, f"the image has no pixels ({width} x {height})")
    if width * height > MAX_CELLS:
        msg = (f"image of {width} x {height} pixels is larger than romap reads "
               f"({MAX_CELLS:,} pixels); crop it or save it at a coarser resolution")
        raise InputError(path, msg)


_PGM_TOKEN = re.compile(rb"\s*(?:#[^\n]*(?:\n|$)\s*)*([^\s#]+)")
#: The header (magic, width, height, maximum value and comments) must fit in this many bytes.
_PGM_HEADER_BYTES = 65536


def _pgm_header(path: Path, data: bytes) -> tuple[int, int, int, int]:
    """Width, height, maximum value and the offset just after them, from a PGM file's start;
    the size is checked before the pixels are read."""
    if data[:2] not in (b"P2", b"P5"):
        raise InputError(path, f"not a PGM image: starts with {data[:2]!r}, expected P2 or P5")
    pos, values = 2, []
    for what in ("width", "height", "maximum value"):
        m = _PGM_TOKEN.match(data, pos)
        if m is None or not m.group(1).isdigit():
            found = "end of header" if m is None else repr(m.group(1)[:20].decode("latin-1"))
            raise InputError(path, f"PGM header: expected the {what} as an integer, got {found}")
        values.append(int(m.group(1)))
        pos = m.end()
    width, height, max_value = values
    if not 0 < max_value < 65536:
        raise InputError(path, f"PGM header: maximum value must be 1-65535, got {max_value}")
    _check_size(path, width, height)
    return width, height, max_value, pos


def read_pgm(path: Path) -> Pixels:
    """A PGM image (P2 ASCII or P5 binary, maximum value up to 65535), strictly parsed."""
    from romap.io.atomic import open_for_reading  # noqa: PLC0415

    with open_for_reading(path) as handle:
        data = handle.read(_PGM_HEADER_BYTES)
        width, height, max_value, pos = _pgm_header(path, data)
        if len(data) == _PGM_HEADER_BYTES:
            data += handle.read()
    n = width * height
    if data[:2] == b"P5":
        if pos >= len(data) or not data[pos:pos + 1].isspace():
            raise InputError(path, "PGM header: expected one whitespace byte before the pixels")
        raw = data[pos + 1:]
        dtype = np.dtype(">u2") if max_value > 255 else np.dtype(np.uint8)
        if len(raw) < n * dtype.itemsize:
            msg = (f"PGM data: expected {n * dtype.itemsize} bytes of pixels for {width} x "
                   f"{height}, found {len(raw)}")
            raise InputError(path, msg)
        samples = np.frombuffer(raw, dtype=dtype, count=n).astype(np.uint16)
    else:
        tokens = data[pos:].split()
        bad = next((t for t in tokens if not (t.isdigit() and len(t) <= 5)), None)
        if bad is not None:  # numpy would take "-5", "+5", "1_0" and fail on 20 digits
            shown = bad[:20].decode("latin-1")
            raise InputError(path, f"PGM data: pixel value {shown!r} is not an integer 0-65535")
        samples = np.array(tokens, dtype=np.int64)
        if len(samples) != n:
            raise InputError(path, f"PGM data: expected {n} pixel values, found {len(samples)}")
    if samples.size and int(samples.max()) > max_value:
        raise InputError(path, f"PGM data: pixel value {int(samples.max())} above the "
                         f"maximum value {max_value}")
    return Pixels(samples.reshape(height, width, 1).astype(np.uint16), max_value, alpha=False)


def read_png(path: Path) -> Pixels:
    """A PNG image: grey, grey + alpha, RGB, RGBA or palette, 8 or 16 bits per sample."""
    from PIL import Image, UnidentifiedImageError  # noqa: PLC0415

    from romap.io.atomic import open_for_reading  # noqa: PLC0415

    with open_for_reading(path) as handle:
        head = handle.read(24)
        if len(head) == 24 and head[12:16] == b"IHDR":  # size from the header, before Pillow
            _check_size(path, int.from_bytes(head[16:20]), int.from_bytes(head[20:24]))
        handle.seek(0)
        try:
            image = Image.open(handle)
            if image.format != "PNG":
                raise InputError(path, f"expected a PNG image, found {image.format}")
            image.load()
        except (UnidentifiedImageError, OSError, SyntaxError, ValueError) as err:
            raise InputError(path, f"not a readable PNG image: {err}") from None
    mode = image.mode
    if mode in ("P", "PA"):
        image = image.convert("RGBA")
    elif mode == "1":
        image = image.convert("L")
    mode = image.mode
    if mode.startswith("I"):  # 16-bit grey ("I;16", "I;16B") or 32-bit integer
        samples = np.asarray(image, dtype=np.int64)
        max_value = 65535 if samples.max(initial=0) > 255 or "16" in mode else 255
        return Pixels(samples[..., None].astype(np.uint16), max_value, alpha=False)
    samples = np.asarray(image)
    if samples.ndim == 2:
        samples = samples[..., None]
    return Pixels(samples.astype(np.uint16), 255, alpha=mode in ("LA", "RGBA"))


def read_pixels(path: str | Path) -> Pixels:
    """Decode a PGM or PNG file (chosen by its first bytes, so a misnamed file still works)."""
    from romap.io.atomic import open_for_reading  # noqa: PLC0415

    p = Path(path)
    with open_for_reading(p) as handle:
        magic = handle.read(8)
    if magic[:2] in (b"P2", b"P5"):
        return read_pgm(p)
    if magic.startswith(b"\x89PNG"):
        return read_png(p)
    if p.suffix.lower() == ".pgm":
        return read_pgm(p)  # names what is wrong with its header
    raise InputError(p, f"not a PGM or PNG image (starts with {magic[:4]!r})")


def pixels_to_cells(pixels: Pixels, thresholds: Thresholds) -> np.ndarray:
    """(H, W) int8 cell states in *image* row order (row 0 at the top), map_server rules."""
    t = thresholds
    samples = pixels.samples
    h, w, c = samples.shape
    colour = c - 1 if pixels.alpha else c
    out = np.empty((h, w), dtype=np.int8)
    for r0 in range(0, h, _ROW_BLOCK):
        block = samples[r0:r0 + _ROW_BLOCK].astype(np.float32)
        if t.mode == "raw":
            value = block[..., 0]
            cells = np.full(value.shape, UNKNOWN, dtype=np.int8)
            cells[value <= 100.0 * t.free] = FREE
            cells[(value >= 100.0 * t.occupied) & (value <= 100.0)] = OCCUPIED
            out[r0:r0 + _ROW_BLOCK] = cells
            continue
        shade = block[..., :colour].mean(axis=-1) / float(pixels.max_value)
        occupancy = shade if t.negate else 1.0 - shade
        cells = np.full(shade.shape, UNKNOWN, dtype=np.int8)
        cells[occupancy < t.free] = FREE
        cells[occupancy > t.occupied] = OCCUPIED
        if t.mode == "scale" and pixels.alpha:
            cells[block[..., -1] < float(pixels.max_value)] = UNKNOWN
        out[r0:r0 + _ROW_BLOCK] = cells
    return out


def check_thresholds(path: str | Path, t: Thresholds) -> None:
    """One-line :class:`InputError` naming ``path`` unless 0 <= free < occupied <= 1 and the mode
    is one of :data:`MODES`."""
    for name, value in (("free_thresh", t.free), ("occupied_thresh", t.occupied)):
        if not (math.isfinite(value) and 0.0 <= value <= 1.0):
            raise InputError(path, f"{name} must be a number in [0, 1], got {value}")
    if not t.free < t.occupied:
        raise InputError(path, f"free_thresh ({t.free}) must be below occupied_thresh "
                         f"({t.occupied})")
    if t.mode not in MODES:
        raise InputError(path, f"mode must be one of {', '.join(MODES)}, got {t.mode!r}")


def check_resolution(path: str | Path | None, resolution: object) -> float:
    """``resolution`` as a positive finite float, else a one-line :class:`InputError`."""
    ok = isinstance(resolution, int | float) and not isinstance(resolution, bool)
    if not (ok and math.isfinite(float(resolution)) and float(resolution) > 0):  # type: ignore[arg-type]
        raise InputError(path, f"resolution must be a positive number of metres per pixel, "
                         f"got {resolution!r}")
    return float(resolution)  # type: ignore[arg-type]


def image_grid(path: str | Path, resolution: float, origin: tuple[float, float] = (0.0, 0.0),
               thresholds: Thresholds | None = None) -> OccupancyGrid:
    """The occupancy grid of a floor image at ``resolution`` m/pixel, bottom-left at ``origin``.

    An image that is all one cell state (nothing free, or nothing occupied) is refused: it holds
    no map.
    """
    t = thresholds or Thresholds()
    res = check_resolution(path, resolution)
    check_thresholds(path, t)
    cells = pixels_to_cells(read_pixels(path), t)
    n_free, n_occ = int(np.count_nonzero(cells == FREE)), int(np.count_nonzero(cells == OCCUPIED))
    if n_free == 0 or n_occ == 0:
        what = "free" if n_free == 0 else "occupied"
        msg = (f"the image holds no {what} cells (one colour?), so it holds no map; with "
               f"occupied_thresh {t.occupied}, free_thresh {t.free}, negate {int(t.negate)}")
        raise InputError(path, msg)
    return OccupancyGrid(cells[::-1].copy(), res, origin)
