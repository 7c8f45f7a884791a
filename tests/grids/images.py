"""Writing small test images: PGM by hand (the format under test is parsed by romap), PNG with
Pillow, and a PNG header claiming a huge size without its pixels."""

from __future__ import annotations

import struct
import zlib
from pathlib import Path

import numpy as np
from PIL import Image


def write_pgm(path: Path, pixels: np.ndarray, max_value: int = 255, ascii_: bool = False) -> Path:
    """Write (H, W) integer pixels as P5 (binary) or P2 (ASCII) PGM with a comment line."""
    h, w = pixels.shape
    if ascii_:
        body = "\n".join(" ".join(str(int(v)) for v in row) for row in pixels)
        path.write_bytes(f"P2\n# test image\n{w} {h}\n{max_value}\n{body}\n".encode())
        return path
    dtype = ">u2" if max_value > 255 else np.uint8
    header = f"P5\n# test image\n{w} {h}\n{max_value}\n".encode()
    path.write_bytes(header + np.asarray(pixels, dtype=dtype).tobytes())
    return path


def write_png(path: Path, pixels: np.ndarray, mode: str | None = None) -> Path:
    """Write pixels with Pillow: (H, W) grey, (H, W, 3) RGB, (H, W, 4) RGBA, uint16 -> 16-bit."""
    arr = np.asarray(pixels)
    if arr.dtype == np.uint16:
        Image.fromarray(arr.astype(np.uint16)).save(path)
    else:
        Image.fromarray(arr.astype(np.uint8), mode=mode).save(path)
    return path


def write_png_header(path: Path, width: int, height: int) -> Path:
    """A PNG whose header claims ``width`` x ``height`` grey pixels but holds almost no data."""

    def chunk(kind: bytes, data: bytes) -> bytes:
        return (struct.pack(">I", len(data)) + kind + data
                + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))

    ihdr = struct.pack(">IIBBBBB", width, height, 8, 0, 0, 0, 0)
    idat = zlib.compress(b"\x00" * 16)
    path.write_bytes(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", idat)
                     + chunk(b"IEND", b""))
    return path


def room_picture(h: int = 20, w: int = 30) -> np.ndarray:
    """(H, W) uint8 floor picture: white free space inside a black 1-pixel frame, grey unknown
    (205, as map_saver writes) outside it."""
    img = np.full((h, w), 205, dtype=np.uint8)
    img[2:-2, 2:-2] = 0
    img[3:-3, 3:-3] = 254
    return img
