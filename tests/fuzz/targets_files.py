"""Fuzz targets of the binary readers: occupancy grids (map_server YAML, PGM, PNG) and ROS bags.

A ROS bag is written once per scratch folder (``tests.io.test_rosbag.make_bag``); every input is
that bag with a few bytes changed or cut, copied over the one reused bag file.
"""

from __future__ import annotations

import io
import shutil
from pathlib import Path

import numpy as np
from hypothesis import strategies as st
from PIL import Image

from romap.grids.read import read_grid
from tests.fuzz.harness import Target
from tests.fuzz.mutations import arbitrary, mutated, split_tokens

YAML = ("image: map.pgm\nresolution: 0.05\norigin: [-1.5, 2.0, 0.0]\nnegate: 0\n"
        "occupied_thresh: 0.65\nfree_thresh: 0.196\nmode: trinary\n")
YAML_TOKENS = [b"image", b"resolution", b"origin", b"mode", b"negate", b"scale", b"raw",
               b": ", b"[", b"]", b"{", b"}", b"&a", b"*a", b"!!python/object", b"- ", b"'",
               b'"', b"~", b"map.png", b"../", b"/dev/zero", b"1e400", b".nan", b"-.inf"]


def _picture() -> np.ndarray:
    img = np.full((12, 16), 205, dtype=np.uint8)
    img[2:-2, 2:-2] = 0
    img[3:-3, 3:-3] = 254
    return img


def _pgm(binary: bool) -> bytes:
    img = _picture()
    h, w = img.shape
    if binary:
        return f"P5\n# romap\n{w} {h}\n255\n".encode() + img.tobytes()
    body = "\n".join(" ".join(str(v) for v in row) for row in img)
    return f"P2\n# romap\n{w} {h}\n255\n{body}\n".encode()


def _png(mode: str) -> bytes:
    out = io.BytesIO()
    img = _picture()
    if mode == "RGBA":
        img = np.dstack([img, img, img, np.full_like(img, 255)])
    Image.fromarray(img, mode=mode).save(out, format="PNG")
    return out.getvalue()


def grid(scratch: Path) -> list[Target]:
    """map_server YAML beside a valid image; PGM (P5, P2) and PNG (grey, RGBA) bytes."""
    yaml_path = scratch / "map.yaml"
    (scratch / "map.pgm").write_bytes(_pgm(True))
    (scratch / "map.png").write_bytes(_png("L"))
    targets = []

    def yaml_feed(data: bytes) -> None:
        yaml_path.write_bytes(data)
        read_grid(yaml_path).cells.sum()

    tokens = split_tokens(YAML) + YAML_TOKENS
    targets.append(Target("grid:yaml-mutated", mutated(YAML.encode(), tokens), yaml_feed))
    targets.append(Target("grid:yaml-bytes", arbitrary(), yaml_feed))
    for name, valid, suffix in [("pgm-p5", _pgm(True), ".pgm"), ("pgm-p2", _pgm(False), ".pgm"),
                                ("png-grey", _png("L"), ".png"),
                                ("png-rgba", _png("RGBA"), ".png")]:
        path = scratch / f"fuzz{suffix}"

        def feed(data: bytes, path: Path = path) -> None:
            path.write_bytes(data)
            read_grid(path, resolution=0.05).cells.sum()

        targets.append(Target(f"grid:{name}", mutated(valid, [b"\x00", b"\xff", b" ", b"\n",
                                                               b"#", b"65535", b"0"]), feed))
    return targets


def _byte_edits(valid: bytes) -> st.SearchStrategy[bytes]:
    """``valid`` with 1-6 bytes set to drawn values and perhaps cut (damage, not new syntax);
    drawn as one byte string: 5 bytes per edit (4 of offset, 1 of value), 4 of cut at the end
    when its length is odd."""
    def apply(program: bytes) -> bytes:
        data = bytearray(valid)
        for k in range(0, len(program) - 4, 5):
            data[int.from_bytes(program[k:k + 4], "big") % len(data)] = program[k + 4]
        if len(program) % 2:
            data = data[: int.from_bytes(program[-4:], "big") % len(data)]
        return bytes(data)

    return st.binary(min_size=5, max_size=34).map(apply)


def _read_bag(path: Path) -> None:
    from romap.io.rosbag import read_rosbag  # noqa: PLC0415

    read_rosbag(path)


def ros1_bag(scratch: Path) -> list[Target]:
    """A ROS 1 bag with byte damage, or with a few edits in the style of the text targets."""
    from tests.io.test_rosbag import make_bag  # noqa: PLC0415

    (scratch / "source").mkdir()
    valid = make_bag(scratch / "source", 1).read_bytes()
    path = scratch / "fuzz.bag"

    def feed(data: bytes) -> None:
        path.write_bytes(data)
        _read_bag(path)

    return [Target("ros1:byte-damage", _byte_edits(valid), feed),
            Target("ros1:mutated", mutated(valid, [b"\x00", b"\xff", b"op=", b"conn="]), feed)]


def ros2_bag(scratch: Path) -> list[Target]:
    """ROS 2 bag folders (sqlite3 and mcap): damaged storage file or edited metadata.yaml."""
    from tests.io.test_rosbag import make_bag  # noqa: PLC0415

    targets = []
    for storage, mcap in [("sqlite3", False), ("mcap", True)]:
        (scratch / storage).mkdir()
        source = make_bag(scratch / storage, 2, mcap=mcap)
        folder = scratch / f"fuzz-{storage}"
        shutil.copytree(source, folder)
        data_file = next(p for p in folder.iterdir() if p.name != "metadata.yaml")
        metadata = (folder / "metadata.yaml").read_bytes()
        storage_bytes = data_file.read_bytes()

        def damage(data: bytes, folder: Path = folder, data_file: Path = data_file,
                   metadata: bytes = metadata) -> None:
            (folder / "metadata.yaml").write_bytes(metadata)
            data_file.write_bytes(data)
            _read_bag(folder)

        def edit_metadata(data: bytes, folder: Path = folder, data_file: Path = data_file,
                          original: bytes = storage_bytes) -> None:
            data_file.write_bytes(original)
            (folder / "metadata.yaml").write_bytes(data)
            _read_bag(folder)

        tokens = split_tokens(metadata.decode()) + YAML_TOKENS
        targets += [Target(f"ros2-{storage}:byte-damage", _byte_edits(storage_bytes), damage),
                    Target(f"ros2-{storage}:metadata", mutated(metadata, tokens),
                           edit_metadata)]
    return targets
