"""A run's files as one unit: staged, committed together, old set removed, lock, clean-up."""

from __future__ import annotations

import json
import multiprocessing
import os
import subprocess
import sys
from pathlib import Path

import pytest

from romap.errors import InputError
from romap.io.atomic import atomic_write_text
from romap.io.output_set import LOCK, MANIFEST, OutputSet


def _run(folder: Path, names: dict[str, str], *, force: bool = False) -> None:
    with OutputSet(folder, force=force) as outputs:
        for name, text in names.items():
            atomic_write_text(outputs.path(name), text)
        outputs.commit()


def _visible(folder: Path) -> set[str]:
    return {p.name for p in folder.iterdir() if not p.name.startswith(".")}


def test_second_run_replaces_the_first_runs_files(tmp_path: Path) -> None:
    out = tmp_path / "out"
    _run(out, {"map.json": "a", "hallway_5.png": "a"})
    _run(out, {"map.json": "b", "hallway_1.png": "b"})
    assert _visible(out) == {"map.json", "hallway_1.png"}
    assert (out / "map.json").read_text() == "b"
    manifest = json.loads((out / MANIFEST).read_text())
    assert manifest["complete"] is True and manifest["files"] == ["hallway_1.png", "map.json"]
    assert sorted(p.name for p in out.iterdir()) == [MANIFEST, "hallway_1.png", "map.json"]


def test_a_failed_run_leaves_the_old_set_whole(tmp_path: Path) -> None:
    out = tmp_path / "out"
    _run(out, {"map.json": "a", "overview.png": "a"})
    with pytest.raises(RuntimeError), OutputSet(out) as outputs:
        atomic_write_text(outputs.path("map.json"), "b")
        raise RuntimeError("the picture cannot be drawn")
    assert {n: (out / n).read_text() for n in _visible(out)} == {"map.json": "a",
                                                                 "overview.png": "a"}
    assert sorted(p.name for p in out.iterdir()) == [MANIFEST, "map.json", "overview.png"]


def test_a_failed_run_leaves_no_folder_it_created(tmp_path: Path) -> None:
    out = tmp_path / "new" / "deeper"
    with pytest.raises(RuntimeError), OutputSet(out) as outputs:
        atomic_write_text(outputs.path("map.json"), "b")
        raise RuntimeError("boom")
    assert not (tmp_path / "new").exists()


def test_files_romap_did_not_write_are_refused_without_force(tmp_path: Path) -> None:
    out = tmp_path / "out"
    out.mkdir()
    (out / "map.json").write_text("mine")
    (out / "notes.txt").write_text("mine")
    with pytest.raises(InputError, match=r"was not written by romap .* use --force"):
        _run(out, {"map.json": "romap"})
    assert (out / "map.json").read_text() == "mine"
    _run(out, {"map.json": "romap"}, force=True)
    assert (out / "map.json").read_text() == "romap"
    _run(out, {"other.json": "romap"})
    assert _visible(out) == {"other.json", "notes.txt"}  # the user's file is never removed


def test_a_second_run_on_a_locked_folder_is_refused(tmp_path: Path) -> None:
    out = tmp_path / "out"
    with OutputSet(out):
        child = subprocess.run(
            [sys.executable, "-c", "import sys; from romap.io.output_set import OutputSet\n"
             "try:\n with OutputSet(sys.argv[1]): pass\nexcept Exception as e: print(e)",
             str(out)], capture_output=True, text=True, check=True,
            env={**os.environ, "PYTHONPATH": os.pathsep.join(sys.path)})
        assert "another romap run is writing to this folder" in child.stdout
    assert not (out / LOCK).exists()
    _run(out, {"a": "1"})  # free again


def _killed_run(out: str) -> None:
    with OutputSet(out) as outputs:
        atomic_write_text(outputs.path("map.json"), "half")
        os._exit(9)  # as kill -9: no clean-up runs


def test_the_next_run_removes_what_a_killed_run_left(tmp_path: Path) -> None:
    out = tmp_path / "out"
    _run(out, {"map.json": "a"})
    proc = multiprocessing.get_context("fork").Process(target=_killed_run, args=(str(out),))
    proc.start()
    proc.join()
    assert proc.exitcode == 9
    assert any(p.name.startswith(".romap-staging-") for p in out.iterdir())
    assert (out / "map.json").read_text() == "a"
    _run(out, {"map.json": "b"})
    assert sorted(p.name for p in out.iterdir()) == [MANIFEST, "map.json"]


def test_stale_atomic_temporaries_are_removed(tmp_path: Path) -> None:
    dead = subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"],
                          capture_output=True, text=True, check=True).stdout.strip()
    stale = tmp_path / f".o.json.romap-{dead}-abc.tmp"
    stale.write_text("half")
    live = tmp_path / f".o.json.romap-{os.getpid()}-abc.tmp"
    live.write_text("being written")
    with OutputSet() as outputs:
        atomic_write_text(outputs.path(tmp_path / "o.json"), "{}")
        outputs.commit()
    assert not stale.exists() and live.exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == [live.name, "o.json"]


def test_single_files_appear_together_or_not_at_all(tmp_path: Path) -> None:
    (tmp_path / "o.json").write_text("old")
    with pytest.raises(RuntimeError), OutputSet() as outputs:
        atomic_write_text(outputs.path(tmp_path / "o.json"), "new")
        raise RuntimeError("full disk while drawing o.png")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["o.json"]
    assert (tmp_path / "o.json").read_text() == "old"


def test_a_manifest_that_is_not_ours_is_not_trusted(tmp_path: Path) -> None:
    out = tmp_path / "out"
    out.mkdir()
    (out / MANIFEST).write_text('{"files": ["../../etc/passwd", 3]}')
    with pytest.raises(InputError, match="is not a romap output manifest"):
        _run(out, {"map.json": "a"})
    (out / MANIFEST).write_text('{"files": ["../outside.txt"]}')
    (tmp_path / "outside.txt").write_text("keep")
    _run(out, {"map.json": "a"})
    assert (tmp_path / "outside.txt").read_text() == "keep"
