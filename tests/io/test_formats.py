"""Format dispatch by extension; any format converts to any other without loss of segments."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from romap.errors import InputError
from romap.io import read_map, write_map
from tests.io.random_maps import assert_same_map, random_map


@pytest.mark.parametrize("env", ["a", "l", "n", "u"])
@pytest.mark.parametrize("middle", [".json", ".csv", ".map"])
def test_paper_map_through_any_format(segments_dir: Path, tmp_path: Path, env: str,
                                      middle: str) -> None:
    original = read_map(segments_dir / f"{env}.map")
    write_map(original, tmp_path / f"m{middle}")
    write_map(read_map(tmp_path / f"m{middle}"), tmp_path / "b.map")
    again = read_map(tmp_path / "b.map")
    assert again.ids == original.ids
    np.testing.assert_array_equal(again.true_labels, original.true_labels)
    np.testing.assert_array_equal(again.hallways, original.hallways)
    np.testing.assert_allclose(again.starts, original.starts, rtol=0, atol=1e-9)
    np.testing.assert_allclose(again.ends, original.ends, rtol=0, atol=1e-9)


def test_json_and_csv_agree(tmp_path: Path) -> None:
    seg_map = random_map(7)
    write_map(seg_map, tmp_path / "m.json")
    write_map(read_map(tmp_path / "m.json"), tmp_path / "m.CSV")
    assert_same_map(seg_map, read_map(tmp_path / "m.CSV"), frames=False)


def test_scale_applies_to_paper_files(tmp_path: Path) -> None:
    (tmp_path / "m.map").write_text("L0_0:  (0,0) -- (0.1,0) W\n")
    assert read_map(tmp_path / "m.map", scale=1.0).lengths[0] == pytest.approx(0.1)
    assert read_map(tmp_path / "m.map").lengths[0] == pytest.approx(1.0)


@pytest.mark.parametrize(("name", "shown"), [("m.txt", "'.txt'"), ("m", "no extension")])
def test_unknown_extension(tmp_path: Path, name: str, shown: str) -> None:
    path = tmp_path / name
    expected = f"{path}: unknown map file extension {shown}, expected one of .map, .json, .csv"
    with pytest.raises(InputError) as info:
        read_map(path)
    assert str(info.value) == expected
    with pytest.raises(InputError) as info:
        write_map(random_map(0, n=2), path)
    assert str(info.value) == expected
    assert not path.exists()


def test_missing_file(tmp_path: Path) -> None:
    with pytest.raises(InputError) as info:
        read_map(tmp_path / "nope.json")
    assert str(info.value) == f"{tmp_path / 'nope.json'}: no such file"


@pytest.mark.parametrize("name", ["maps", "maps.json"])
def test_directory_is_not_a_map(tmp_path: Path, name: str) -> None:
    folder = tmp_path / name
    folder.mkdir()
    expected = f"{folder}: is a directory, expected a map file (.map, .json or .csv)"
    with pytest.raises(InputError) as info:
        read_map(folder)
    assert str(info.value) == expected
    with pytest.raises(InputError) as info:
        write_map(random_map(0, n=2), folder)
    assert str(info.value) == expected
