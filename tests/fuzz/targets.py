"""Every reader romap has, as fuzz targets: hostile inputs drawn from a valid file of its format.

``READERS`` maps a reader's name to a builder that makes its targets in a scratch folder (valid
files written once, one input file reused for every example: no temporary folder per input).
Each reader gets mutated valid files, token soup and arbitrary bytes, plus what is special to
it (compressed CARMEN logs, edited model documents, the files of a ROS 2 bag folder).
"""

from __future__ import annotations

import bz2
import copy
import gzip
import json
import lzma
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
from hypothesis import strategies as st

from romap.io import read_map
from romap.io.csv_format import format_csv_map
from romap.io.json_format import format_json_map
from romap.io.paper_format import format_paper_map
from romap.io.trajectory import format_tum, read_tum
from romap.scan_log import ScanLog
from tests.fuzz.harness import Target, one_line
from tests.fuzz.mutations import arbitrary, mutated, soup, split_tokens
from tests.io.random_maps import random_map

Builder = Callable[[Path], list[Target]]


def _file_targets(name: str, path: Path, valid: bytes, read: Callable[[Path], Any],
                  extra: list[bytes] = ()) -> list[Target]:
    """Mutated valid file, token soup and arbitrary bytes, each written to ``path`` and read."""
    tokens = split_tokens(valid.decode("utf-8", "replace")) + list(extra)

    def feed(data: bytes) -> None:
        path.write_bytes(data)
        read(path)

    return [Target(f"{name}:mutated", mutated(valid, tokens), feed),
            Target(f"{name}:soup", soup(tokens), feed),
            Target(f"{name}:bytes", arbitrary(), feed)]


def _map_targets(suffix: str, text: str) -> Builder:
    return lambda scratch: _file_targets(suffix, scratch / f"m{suffix}", text.encode(), read_map)


def _model(scratch: Path) -> list[Target]:
    from romap.labeler import Labeler  # noqa: PLC0415
    from romap.learning.defaults import packaged_model_path  # noqa: PLC0415
    from tests.learning.test_model_file_fuzz import JSON_VALUES, PATHS, _edit  # noqa: PLC0415

    path = scratch / "model.json"
    valid = packaged_model_path("default_model.json").read_bytes()
    room = packaged_model_path("room_model.json").read_bytes()
    doc = json.loads(valid)

    def load(p: Path) -> None:
        Labeler.load(p)

    def edited(edits: list) -> None:
        new = copy.deepcopy(doc)
        for where, action, value in edits:
            try:
                _edit(new, where, action, value)
            except (KeyError, IndexError, TypeError):
                continue  # an earlier edit removed or replaced the parent
        path.write_text(json.dumps(new), encoding="utf-8", errors="surrogatepass")
        load(path)

    edits = st.lists(st.tuples(st.sampled_from(PATHS),
                               st.sampled_from(["replace", "delete", "add"]), JSON_VALUES),
                     min_size=1, max_size=3)
    return [*_file_targets("model", path, valid, load),
            _file_targets("room-model", path, room, load)[0],
            Target("model:edited", edits, edited)]


def _world(scratch: Path) -> list[Target]:
    from romap.sim import read_world  # noqa: PLC0415
    from tests.sim.test_world_reader import _SMALL  # noqa: PLC0415

    def read(p: Path) -> None:
        read_world(p).surfaces()

    return _file_targets("world", scratch / "w.json", _SMALL.encode(), read)


CARMEN_LINES = [
    "FLASER 4 1.0 2.5 81.91 3.0 1.0 2.0 0.5 1.1 2.1 0.6 10.0 host 10.0",
    "RLASER 2 1.0 2.0 1.0 2.0 0.5 1.1 2.1 0.6 10.5 host 10.5",
    "ROBOTLASER1 0 -1.5 3.0 0.5 20.0 0.01 0 3 1.0 2.0 3.0 0 1.0 2.0 0.5 0.9 2.0 0.5 "
    "0 0 0.5 0.3 1000000 11.0 host 11.0",
    "RAWLASER1 0 -1.5 3.0 0.5 20.0 0.01 0 3 1.0 2.0 3.0 2 7 8 11.5 host 11.5",
    "ODOM 0.0 0.0 0.1 0 0 0 9.0 host 9.0",
    "ODOM 1.0 0.5 0.2 0 0 0 12.0 host 12.0",
    "PARAM robot_frontlaser_offset 0.2 host 0",
    "# comment",
]
COMPRESS = {"plain": lambda b: b, "gz": gzip.compress, "bz2": bz2.compress,
            "xz": lzma.compress}


def _check_log(log: ScanLog) -> None:
    assert len(log) > 0
    assert log.beam_ranges.shape == log.beam_angles.shape == (log.offsets[-1],)
    finite = log.beam_ranges[np.isfinite(log.beam_ranges)]
    assert np.all(finite > 0)


def _carmen(scratch: Path) -> list[Target]:
    from romap.errors import InputError  # noqa: PLC0415
    from romap.io.logs import read_log  # noqa: PLC0415

    path = scratch / "robot.log"
    valid = ("\n".join(CARMEN_LINES) + "\n").encode()
    tokens = [*split_tokens(valid.decode()), b"FLASER", b"ODOM", b"ROBOTLASER1", b"99999999"]

    def read_both(p: Path) -> None:  # strict and lenient: a log or one InputError line each
        for lenient in (False, True):
            try:
                _check_log(read_log(p, lenient=lenient))
            except InputError as err:
                one_line(err)

    def compressed(args: tuple[str, bytes]) -> None:
        kind, data = args
        path.write_bytes(COMPRESS[kind](data))
        read_both(path)

    def damaged_gzip(args: tuple[int, bytes]) -> None:
        cut, junk = args
        data = gzip.compress(valid * 20)
        cut %= len(data)
        path.write_bytes(data[:cut] + junk + data[cut + len(junk):])
        read_both(path)

    kinds = st.sampled_from(sorted(COMPRESS))
    magic = st.sampled_from([b"\x1f\x8b", b"BZh", b"\xfd7zXZ"])
    return [*_file_targets("carmen", path, valid, read_both, tokens),
            Target("carmen:compressed-mutated", st.tuples(kinds, mutated(valid, tokens)),
                   compressed),
            Target("carmen:magic+garbage", st.tuples(magic, st.binary(max_size=200)).map(
                b"".join), lambda data: (path.write_bytes(data), read_both(path))),
            Target("carmen:damaged-gzip", st.tuples(st.integers(0, 10_000),
                                                    st.binary(max_size=8)), damaged_gzip)]


def _tum(scratch: Path) -> list[Target]:
    poses = np.array([[0.0, 1.0, -2.0, 0.1], [0.5, 1.5, -2.5, -3.0], [1.0, 0.0, 0.0, 3.1]])
    valid = ("# t x y z qx qy qz qw\n" + format_tum(poses)).encode()
    return _file_targets("tum", scratch / "t.tum", valid, read_tum)


def _truth(scratch: Path) -> list[Target]:
    from romap.grids.truth import read_room_truth  # noqa: PLC0415

    doc = {"format": "romap-room-truth", "version": 1, "log": "x", "how": "by hand",
           "regions": [{"name": "room T1", "kind": "room",
                        "polygon": [[0, 0], [4, 0], [4, 3], [0, 3]]},
                       {"name": "hall", "kind": "hallway", "polygon": [[4, 0], [9, 0], [9, 1]]}]}
    return _file_targets("truth", scratch / "truth.json", json.dumps(doc, indent=1).encode(),
                         read_room_truth)


def _maps() -> dict[str, Builder]:
    return {".map": _map_targets(".map", format_paper_map(random_map(0, n=4,
                                                                     all_in_hallways=True))),
            ".json": _map_targets(".json", format_json_map(random_map(1, n=4))),
            ".csv": _map_targets(".csv", format_csv_map(random_map(2, n=4)))}


def readers() -> dict[str, Builder]:
    """Reader name -> builder of its targets (grids and ROS bags in their own modules)."""
    from tests.fuzz.targets_files import grid, ros1_bag, ros2_bag  # noqa: PLC0415

    return {**_maps(), "tum": _tum, "world": _world, "truth": _truth, "model": _model,
            "carmen": _carmen, "grid": grid, "ros1-bag": ros1_bag, "ros2-bag": ros2_bag}
