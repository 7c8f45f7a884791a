"""simulate_to_dir: where the picture goes, and nothing written when the picture path is bad."""

from __future__ import annotations

from pathlib import Path

import pytest

from romap.errors import InputError, RomapError
from romap.sim import Scanner, generate_world
from romap.sim.run import simulate_to_dir
from romap.sim.world import World

_FAST = Scanner(beams=181, scan_spacing=1.0)


@pytest.fixture(scope="module")
def world() -> World:
    return generate_world("office", seed=0, hallway_length=(6.0, 6.0))


def test_bad_picture_extension_writes_nothing(world: World, tmp_path: Path) -> None:
    out = tmp_path / "out"
    with pytest.raises(InputError, match=r"x\.jpg: unknown picture extension '\.jpg'"):
        simulate_to_dir(world, out, scanner=_FAST, picture=tmp_path / "x.jpg")
    assert not out.exists() and list(tmp_path.iterdir()) == []


def test_picture_is_a_plain_path_and_default_lands_in_out(world: World, tmp_path: Path,
                                                          monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(tmp_path)
    for name in ("w.png", "pics/w.svg"):  # relative to the working directory, not to out_dir
        files = simulate_to_dir(world, "out", scanner=_FAST, picture=name)
        assert files.picture_path == Path(name) and Path(name).is_file()
        assert not (Path("out") / name).exists()
    files = simulate_to_dir(world, "out2", scanner=_FAST)
    assert files.picture_path == Path("out2/world.png") and files.picture_path.is_file()
    files = simulate_to_dir(world, "out3", scanner=_FAST, picture=None)
    assert files.picture_path is None and sorted(p.name for p in Path("out3").iterdir()) == [
        "scans.log.gz", "truth.npz", "world.json"]


def test_unusable_outputs_fail_before_simulating(world: World, tmp_path: Path) -> None:
    (tmp_path / "file").write_text("x")
    with pytest.raises(InputError, match="is a file, expected an output folder"):
        simulate_to_dir(world, tmp_path / "file", scanner=_FAST)
    (tmp_path / "dir.png").mkdir()
    with pytest.raises(InputError, match="is a folder, expected a picture file name"):
        simulate_to_dir(world, tmp_path / "o", scanner=_FAST, picture=tmp_path / "dir.png")
    assert not (tmp_path / "o").exists()


def test_a_world_that_cannot_be_scanned_leaves_no_folder(tmp_path: Path) -> None:
    with pytest.raises(RomapError, match="no trajectory"):
        simulate_to_dir(World(), tmp_path / "o", scanner=_FAST)
    assert not (tmp_path / "o").exists()
