"""``romap simulate``: the files it writes read back, its flags, and one-line errors."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from romap.cli import main
from romap.sim import read_world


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
    carmen = pytest.importorskip("romap.io.carmen", reason="CARMEN reader not merged yet")
    log = carmen.read_carmen(out / "scans.log.gz")
    assert len(log) == truth["hits"].shape[0]
    assert np.all(truth["hits"][np.isfinite(log.ranges)] >= 0)  # every return hit a surface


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
    (["--dropout", "1.5"], "scanner: dropout must be in [0, 1)"),
    (["--length", "2"], "--length must be at least 5 metres, got 2.0"),
])
def test_errors_are_one_line(tmp_path: Path, capsys: pytest.CaptureFixture[str],
                             argv: list[str], message: str) -> None:
    assert main(["simulate", "--out", str(tmp_path / "x"), *argv]) == 1
    err = capsys.readouterr().err
    assert err.startswith("romap simulate: error: ") and message in err
    assert err.count("\n") == 1
