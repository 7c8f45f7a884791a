"""Floor images to cells: PGM and PNG flavours, map_server thresholds, row flip, bad files."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from romap.errors import InputError
from romap.grids import FREE, OCCUPIED, UNKNOWN
from romap.grids.image import MAX_CELLS, Thresholds, image_grid, pixels_to_cells, read_pixels
from tests.grids.images import room_picture, write_pgm, write_png, write_png_header


def _expected(img: np.ndarray) -> np.ndarray:
    """Cells of ``room_picture`` under the default trinary thresholds, grid row order."""
    cells = np.full(img.shape, UNKNOWN, dtype=np.int8)
    cells[img == 0] = OCCUPIED
    cells[img == 254] = FREE
    return cells[::-1]


@pytest.mark.parametrize("ascii_", [False, True])
def test_pgm_reads_as_map_server_does(tmp_path: Path, ascii_: bool) -> None:
    img = room_picture()
    img[3, 3] = 100  # grey: occupancy 0.61, between the thresholds -> unknown
    grid = image_grid(write_pgm(tmp_path / "m.pgm", img, ascii_=ascii_), 0.05)
    expected = _expected(img)
    expected[-1 - 3, 3] = UNKNOWN
    assert np.array_equal(grid.cells, expected)
    assert grid.resolution == 0.05 and grid.origin == (0.0, 0.0)


def test_sixteen_bit_pgm_and_png(tmp_path: Path) -> None:
    img = room_picture().astype(np.uint16) * 257  # same shades on 0-65535
    for path in (write_pgm(tmp_path / "m.pgm", img, max_value=65535),
                 write_png(tmp_path / "m.png", img)):
        assert np.array_equal(image_grid(path, 0.1).cells, _expected(room_picture())), path


def test_png_grey_rgb_rgba_and_palette_agree(tmp_path: Path) -> None:
    img = room_picture()
    rgb = np.repeat(img[..., None], 3, axis=2)
    rgba = np.concatenate([rgb, np.full((*img.shape, 1), 255, np.uint8)], axis=2)
    paths = [write_png(tmp_path / "g.png", img), write_png(tmp_path / "c.png", rgb),
             write_png(tmp_path / "a.png", rgba)]
    Image.fromarray(img).convert("P").save(tmp_path / "p.png")
    paths.append(tmp_path / "p.png")
    for path in paths:
        assert np.array_equal(image_grid(path, 0.05).cells, _expected(img)), path


def test_colour_is_averaged_and_alpha_matters_only_in_scale_mode(tmp_path: Path) -> None:
    px = np.zeros((1, 3, 4), dtype=np.uint8)
    px[0, 0] = (255, 255, 255, 255)   # white: free
    px[0, 1] = (255, 0, 0, 255)       # red: mean 85 -> occupancy 0.67 -> occupied
    px[0, 2] = (255, 255, 255, 0)     # transparent white
    pixels = read_pixels(write_png(tmp_path / "c.png", px))
    assert pixels_to_cells(pixels, Thresholds()).tolist() == [[FREE, OCCUPIED, FREE]]
    scale = Thresholds(mode="scale")
    assert pixels_to_cells(pixels, scale).tolist() == [[FREE, OCCUPIED, UNKNOWN]]


def test_negate_and_raw_mode(tmp_path: Path) -> None:
    pixels = read_pixels(write_pgm(tmp_path / "n.pgm", np.array([[0, 255, 120]])))
    negated = pixels_to_cells(pixels, Thresholds(negate=True))
    assert negated.tolist() == [[FREE, OCCUPIED, UNKNOWN]]
    raw = read_pixels(write_pgm(tmp_path / "r.pgm", np.array([[0, 100, 50, 255, 19, 65]])))
    assert pixels_to_cells(raw, Thresholds(mode="raw")).tolist() == [
        [FREE, OCCUPIED, UNKNOWN, UNKNOWN, FREE, OCCUPIED]]


def test_bare_image_pixel_centres(tmp_path: Path) -> None:
    img = room_picture(h=10, w=12)
    grid = image_grid(write_pgm(tmp_path / "m.pgm", img), 0.25)
    h = img.shape[0]
    for row, col in [(0, 0), (2, 5), (9, 11)]:
        centre = grid.centre_of(grid.cell_of(np.array([(col + 0.5) * 0.25,
                                                       (h - 1 - row + 0.5) * 0.25])))
        assert np.allclose(centre, [(col + 0.5) * 0.25, (h - 1 - row + 0.5) * 0.25])
        assert grid.cells[tuple(grid.cell_of(centre))] == _expected(img)[::-1][row, col]


@pytest.mark.parametrize(("content", "reason"), [
    (b"P6\n2 2\n255\n" + bytes(12), "expected P2 or P5"),
    (b"P5\n2 x\n255\n" + bytes(4), "expected the height as an integer, got 'x'"),
    (b"P5\n2 2\n0\n" + bytes(4), "maximum value must be 1-65535"),
    (b"P5\n2 2\n255\n" + bytes(3), "expected 4 bytes of pixels"),
    (b"P2\n2 2\n255\n1 2 3\n", "expected 4 pixel values, found 3"),
    (b"P2\n2 1\n100\n1 200\n", "above the maximum value 100"),
    (b"P5\n# only a comment", "expected the width as an integer, got end of header"),
    # found by the nightly fuzz run: OverflowError on a value of 20+ digits; numpy also read
    # "-5" (wrapped to 65531), "+5" and "1_0" as pixel values
    (b"P2\n2 1\n255\n1 " + b"7" * 30 + b"\n", "pixel value '77777777777777777777' is not an"),
    (b"P2\n2 1\n255\n1 -5\n", "pixel value '-5' is not an integer 0-65535"),
    (b"P2\n2 1\n255\n+1 5\n", "pixel value '\\+1' is not an integer"),
    (b"P2\n2 1\n255\n1_0 5\n", "pixel value '1_0' is not an integer"),
])
def test_bad_pgm_names_the_file(tmp_path: Path, content: bytes, reason: str) -> None:
    path = tmp_path / "bad.pgm"
    path.write_bytes(content)
    with pytest.raises(InputError, match=reason) as info:
        image_grid(path, 0.05)
    assert str(info.value).startswith(str(path))


def test_huge_images_are_refused_from_the_header(tmp_path: Path) -> None:
    pgm = tmp_path / "huge.pgm"
    pgm.write_bytes(b"P5\n20000 20000\n255\n" + bytes(10))
    png = write_png_header(tmp_path / "huge.png", 20000, 20000)
    for path in (pgm, png):
        with pytest.raises(InputError, match="20000 x 20000 pixels is larger") as info:
            image_grid(path, 0.05)
        assert f"{MAX_CELLS:,}" in str(info.value)


def test_one_colour_image_and_bad_resolution(tmp_path: Path) -> None:
    white = write_pgm(tmp_path / "white.pgm", np.full((5, 5), 255))
    with pytest.raises(InputError, match="no occupied cells"):
        image_grid(white, 0.05)
    black = write_png(tmp_path / "black.png", np.zeros((5, 5), np.uint8))
    with pytest.raises(InputError, match="no free cells"):
        image_grid(black, 0.05)
    good = write_pgm(tmp_path / "m.pgm", room_picture())
    for bad in (0.0, -0.05, float("nan")):
        with pytest.raises(InputError, match="resolution must be a positive"):
            image_grid(good, bad)


def test_not_an_image(tmp_path: Path) -> None:
    path = tmp_path / "m.png"
    path.write_text("hello")
    with pytest.raises(InputError, match="not a PGM or PNG image"):
        image_grid(path, 0.05)
    with pytest.raises(InputError, match="no such file"):
        image_grid(tmp_path / "missing.png", 0.05)
