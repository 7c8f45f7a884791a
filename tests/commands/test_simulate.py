"""``romap simulate``: the files it writes read back, its flags, and one-line errors."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from romap.cli import main
from romap.io.carmen import read_carmen
from romap.sim import generate_world, read_world
from romap.sim.world_io import world_to_dict


def test_simulate_writes_world_log_truth_and_picture(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "sim"
    assert main(["simulate", "--style", "lab", "--seed", "4", "--out", str(out),
                 "--length", "12", "--scan-spacing", "0.5"]) == 0
    text = capsys.readouterr().out
    assert text.startswith("world lab-4: ") and "(FLASER)" in text
    world = read_world(out / "world.json")
    assert world.style == "lab" and world.hallways[0].length == 12.0
    truth = np.load(out / "truth.npz")
    assert truth["hits"].shape[1] == 361
    assert list(truth["surface_ids"]) == world.surfaces().ids
    assert (out / "world.png").read_bytes()[:4] == b"\x89PNG"
    log = read_carmen(out / "scans.log.gz")
    assert len(log) == truth["hits"].shape[0]
    assert np.all(truth["hits"][np.isfinite(log.padded()[0])] >= 0)  # every return hit a surface


def test_simulate_a_given_world_with_another_scanner(tmp_path: Path) -> None:
    first, second = tmp_path / "a", tmp_path / "b"
    assert main(["simulate", "--seed", "1", "--out", str(first), "--length", "8"]) == 0
    assert main(["simulate", "--world", str(first / "world.json"), "--out", str(second),
                 "--beams", "271", "--fov", "270", "--plot", str(tmp_path / "w.svg")]) == 0
    assert (first / "world.json").read_text() == (second / "world.json").read_text()
    head = (tmp_path / "w.svg").read_text()[:200]
    assert "<svg" in head or "<?xml" in head
    import gzip  # noqa: PLC0415

    lines = gzip.decompress((second / "scans.log.gz").read_bytes()).decode().splitlines()
    assert any(line.startswith("ROBOTLASER1 ") for line in lines)


@pytest.mark.parametrize(("argv", "message"), [
    (["--world", "missing.json"], "missing.json: no such file"),
    (["--dropout", "1.5"], "scanner: dropout must be in [0, 1), got 1.5"),
    (["--length", "2"], "--length must be between 5 and 500 metres, got 2.0"),
    (["--length", "inf"], "--length must be between 5 and 500 metres, got inf"),
    (["--length", "nan"], "--length must be between 5 and 500 metres, got nan"),
    (["--length", "1e7"], "--length must be between 5 and 500 metres, got 10000000.0"),
    (["--scan-spacing", "1e-9"], "scanner: scan_spacing must be at least 0.01 m, got 1e-09"),
    (["--max-range", "inf"], "scanner: max_range must be a finite number, got inf"),
    (["--plot", "x.jpg"],
     "x.jpg: unknown picture extension '.jpg', expected one of .png, .svg, .pdf"),
])
def test_errors_are_one_line_and_leave_nothing_behind(
        tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch,
        argv: list[str], message: str) -> None:
    monkeypatch.chdir(tmp_path)
    assert main(["simulate", "--out", "x", *argv]) == 1
    err = capsys.readouterr().err
    assert err.startswith("romap simulate: error: ") and message in err
    assert err.count("\n") == 1
    assert not list(tmp_path.iterdir()), "no half-written output"


def test_plot_is_relative_to_the_working_directory(tmp_path: Path,
                                                   monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(tmp_path)
    assert main(["simulate", "--out", "o", "--length", "6", "--scan-spacing", "1",
                 "--plot", "pics/w.png"]) == 0
    assert (tmp_path / "pics" / "w.png").is_file() and not (tmp_path / "o" / "pics").exists()
    assert main(["simulate", "--out", "o", "--length", "6", "--scan-spacing", "1",
                 "--plot", "w.svg"]) == 0
    assert (tmp_path / "w.svg").is_file() and not (tmp_path / "o" / "w.svg").exists()


def _world_file(tmp_path: Path, change: object = None) -> Path:
    doc = world_to_dict(generate_world("office", seed=0, hallway_length=(6.0, 6.0)))
    if change is not None:
        change(doc)  # type: ignore[operator]
    path = tmp_path / "w.json"
    path.write_text(json.dumps(doc, indent=1))
    return path


@pytest.mark.parametrize(("flags", "message"), [
    (["--style", "lab"], "--style describes a generated hallway and cannot be used with --world"),
    (["--length", "10"], "--length describes a generated hallway"),
    (["--style", "lab", "--length", "10"], "--style and --length describe a generated hallway"),
])
def test_flags_of_generated_worlds_are_refused_with_world(
        tmp_path: Path, capsys: pytest.CaptureFixture[str], flags: list[str],
        message: str) -> None:
    path = _world_file(tmp_path)
    assert main(["simulate", "--world", str(path), "--out", str(tmp_path / "o"), *flags]) == 1
    err = capsys.readouterr().err
    assert message in err and err.count("\n") == 1 and not (tmp_path / "o").exists()


@pytest.mark.parametrize(("change", "message"), [
    (lambda d: d["walls"][0]["points"][0].__setitem__(0, 10**400),
     "an integer of 401 digits"),
    (lambda d: d.__setitem__("door", d.pop("doors")), "unknown key 'door' in the world object"),
])
def test_bad_world_files_are_one_line_errors(tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                             change: object, message: str) -> None:
    path = _world_file(tmp_path, change)
    assert main(["simulate", "--world", str(path), "--out", str(tmp_path / "o")]) == 1
    err = capsys.readouterr().err
    assert err.startswith(f"romap simulate: error: {path}:") and message in err
    assert err.count("\n") == 1


def test_a_reused_out_folder_keeps_only_the_new_run(tmp_path: Path,
                                                    monkeypatch: pytest.MonkeyPatch) -> None:
    import json  # noqa: PLC0415

    monkeypatch.chdir(tmp_path)
    argv = ["simulate", "--out", "o", "--length", "6", "--scan-spacing", "1", "-q"]
    assert main(argv) == 0
    manifest = json.loads((tmp_path / "o" / ".romap-manifest.json").read_text())
    assert manifest["files"] == ["scans.log.gz", "truth.npz", "world.json", "world.png"]
    (tmp_path / "o" / "hallway_5.png").write_text("left by an earlier run")
    manifest["files"].append("hallway_5.png")
    (tmp_path / "o" / ".romap-manifest.json").write_text(json.dumps(manifest))
    (tmp_path / "o" / "notes.txt").write_text("the user's own file")
    assert main([*argv, "--seed", "1"]) == 0
    assert sorted(p.name for p in (tmp_path / "o").iterdir()) == [
        ".romap-manifest.json", "notes.txt", "scans.log.gz", "truth.npz", "world.json",
        "world.png"]
    (tmp_path / "o" / "world.png").unlink()
    (tmp_path / "o" / "world.png").write_text("not romap's any more")
    manifest = json.loads((tmp_path / "o" / ".romap-manifest.json").read_text())
    manifest["files"].remove("world.png")
    (tmp_path / "o" / ".romap-manifest.json").write_text(json.dumps(manifest))
    assert main(argv) == 1  # refuses to replace a file romap did not write
    assert (tmp_path / "o" / "world.png").read_text() == "not romap's any more"
    assert main([*argv, "--force"]) == 0
