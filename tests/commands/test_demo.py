"""``romap demo``: the whole road from simulated scans to labels, scored against the truth."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import pytest

from romap.cli import main

HAVE_PIPELINE = importlib.util.find_spec("romap.pipeline") is not None


def _default_model_or_skip() -> None:
    if not HAVE_PIPELINE:
        pytest.skip("romap.pipeline (extraction) not merged yet")
    from romap.sim.demo import resolve_model  # noqa: PLC0415

    if resolve_model(None) is None:
        pytest.skip("no default model yet (romap.learning.default_model missing)")


@pytest.mark.skipif(not HAVE_PIPELINE, reason="romap.pipeline (extraction) not merged yet")
def test_demo_without_a_model_writes_the_extracted_map(tmp_path: Path) -> None:
    from romap.sim.demo import format_report, run_demo  # noqa: PLC0415

    result = run_demo(tmp_path, style="office", seed=0, length=12.0, label=False)
    assert result.labelling is None
    assert (tmp_path / "map.json").is_file() and (tmp_path / "demo.png").is_file()
    assert result.seg_map.has_truth
    report = format_report(result)
    assert report[0].startswith("simulated office hallway office-0: 12 m")
    assert report[-2] == "labelling: skipped (no model)"


def test_a_bad_model_is_a_one_line_error(tmp_path: Path,
                                         capsys: pytest.CaptureFixture[str]) -> None:
    if not HAVE_PIPELINE:
        pytest.skip("romap.pipeline (extraction) not merged yet")
    code = main(["demo", "--out", str(tmp_path), "--length", "8",
                 "--model", str(tmp_path / "missing.json")])
    err = capsys.readouterr().err
    assert code == 1 and err.startswith("romap demo: error: ") and err.count("\n") == 1


def test_demo_prints_the_accuracy(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    _default_model_or_skip()
    assert main(["demo", "--out", str(tmp_path), "--seed", "0"]) == 0
    out = capsys.readouterr().out
    assert "labelling accuracy against the truth: " in out
    assert (tmp_path / "demo.png").read_bytes()[:4] == b"\x89PNG"
