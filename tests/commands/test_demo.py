"""``romap demo``: the whole road from simulated scans to labels, scored against the truth."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from romap import pipeline
from romap.cli import main
from romap.sim.demo import format_report, run_demo

#: Accuracy floor of ``romap demo`` with its defaults (office, seed 0, 30 m, shipped model).
#: Measured: 100.0% of 33 segments; the floor leaves room for model and extraction changes but
#: fails if labelling breaks (all-Wall would score about 58%).
MIN_DEMO_ACCURACY = 0.87


def test_demo_without_a_model_writes_the_extracted_map(tmp_path: Path) -> None:
    result = run_demo(tmp_path, style="office", seed=0, length=12.0, label=False)
    assert result.labelling is None
    assert (tmp_path / "map.json").is_file() and (tmp_path / "demo.png").is_file()
    assert result.seg_map.has_truth
    report = format_report(result)
    assert report[0].startswith("simulated office hallway office-0: 12 m")
    assert report[-2] == "labelling: skipped (no model)"


@pytest.mark.parametrize(("argv", "message"), [
    (["--length", "8", "--model", "missing.json"], "missing.json"),
    (["--length", "1e9"], "--length must be between 5 and 500 metres, got 1000000000.0"),
    (["--length", "inf"], "--length must be between 5 and 500 metres, got inf"),
    (["--length", "3"], "--length must be between 5 and 500 metres, got 3.0"),
])
def test_errors_are_one_line(tmp_path: Path, capsys: pytest.CaptureFixture[str],
                             monkeypatch: pytest.MonkeyPatch, argv: list[str],
                             message: str) -> None:
    monkeypatch.chdir(tmp_path)
    code = main(["demo", "--out", "d", *argv])
    err = capsys.readouterr().err
    assert code == 1 and err.startswith("romap demo: error: ") and err.count("\n") == 1
    assert message in err
    assert not (tmp_path / "d").exists()


def test_the_model_is_resolved_by_the_pipeline(tmp_path: Path,
                                               monkeypatch: pytest.MonkeyPatch) -> None:
    seen = []

    def resolve(model: object) -> object:
        seen.append(model)
        return real(None)

    real = pipeline.resolve_labeler
    monkeypatch.setattr(pipeline, "resolve_labeler", resolve)
    result = run_demo(tmp_path, seed=0, length=8.0)  # None: the default model, found by pipeline
    assert seen == [None] and result.labelling is not None


def test_demo_prints_an_accuracy_above_the_floor(tmp_path: Path,
                                                 capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["demo", "--out", str(tmp_path), "--seed", "0"]) == 0
    out = capsys.readouterr().out
    match = re.search(r"labelling accuracy against the truth: ([0-9.]+)% of (\d+) segments", out)
    assert match, out
    assert float(match[1]) / 100 >= MIN_DEMO_ACCURACY and int(match[2]) >= 20, out
    assert (tmp_path / "demo.png").read_bytes()[:4] == b"\x89PNG"


def test_demo_scores_a_simulated_building(tmp_path: Path,
                                          capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["demo", "--style", "building", "--out", str(tmp_path), "--seed", "0"]) == 0
    out = capsys.readouterr().out
    assert re.search(r"regions: \d+ hallways, \d+ rooms, \d+ halls; corridor pieces found "
                     r"\d/4", out), out
    match = re.search(r"labelling accuracy against the truth: ([0-9.]+)% of (\d+) labelled "
                      r"segments \(hallways ([0-9.]+)%", out)
    assert match, out
    # every segment is labelled and truth-scored; hallways as well as the hallway styles
    assert int(match[2]) >= 150, out
    assert float(match[3]) / 100 >= MIN_DEMO_ACCURACY, out
    assert (tmp_path / "demo.png").read_bytes()[:4] == b"\x89PNG"
