"""``romap map``: a log to a labelled map, hallway pictures and an overview."""

from __future__ import annotations

import json

import numpy as np
import pytest

from romap import pipeline
from romap.cli import main
from tests.commands.test_extract import carmen_log  # noqa: F401  (fixture)
from tests.scans.raycast import corridor_walls, scan_log, write_flaser


def test_map_without_model_uses_the_shipped_model(carmen_log, tmp_path,  # noqa: F811
                                                  capsys) -> None:
    out = tmp_path / "out"
    assert main(["map", str(carmen_log), "--out", str(out)]) == 0
    names = sorted(p.name for p in out.iterdir())
    assert names == ["hallway_0.png", "map.json", "overview.png"]
    doc = json.loads((out / "map.json").read_text())
    hallway_labels = [seg["label"] for seg in doc["segments"] if seg["hallway"] is not None]
    assert hallway_labels and all(code in {"W", "D", "O"} for code in hallway_labels)
    captured = capsys.readouterr()
    assert "1 hallways, 0 rooms, 0 halls, labels:" in captured.out


def test_map_with_model_labels_hallways(carmen_log, tmp_path, monkeypatch) -> None:  # noqa: F811
    from tests.test_pipeline import LengthLabeler  # noqa: PLC0415

    model_file = tmp_path / "model.json"
    model_file.write_text("{}")
    seen = []

    def fake_resolve(model):
        seen.append(model)
        return LengthLabeler()

    monkeypatch.setattr(pipeline, "resolve_labeler", fake_resolve)
    out = tmp_path / "out"
    assert main(["map", str(carmen_log), "--model", str(model_file), "--out", str(out),
                 "--format", "svg", "-q"]) == 0
    assert seen[0] == str(model_file)  # resolved once, before extraction
    doc = json.loads((out / "map.json").read_text())
    labels = [seg["label"] for seg in doc["segments"] if seg["hallway"] is not None]
    assert labels
    assert set(labels) <= {"W", "D"}
    assert (out / "overview.svg").is_file()
    assert (out / "hallway_0.svg").is_file()
    marg = [seg["marginals"] for seg in doc["segments"] if seg["hallway"] is not None]
    assert np.allclose(np.sum(marg, axis=1), 1.0)


def test_map_missing_model_file_is_an_error(carmen_log, tmp_path, capsys) -> None:  # noqa: F811
    code = main(["map", str(carmen_log), "--model", str(tmp_path / "none.json"), "--out",
                 str(tmp_path / "o"), "-q"])
    assert code == 1
    err = capsys.readouterr().err
    assert err.startswith("romap map: error:")


@pytest.fixture
def no_extraction(monkeypatch):
    """Fail the test if extraction starts (errors must come before it)."""
    def refuse(*args, **kwargs):
        raise AssertionError("extraction ran before the error")

    monkeypatch.setattr(pipeline, "extract_map", refuse)
    monkeypatch.setattr(pipeline, "load_log", refuse)


@pytest.mark.parametrize(("make_out", "reason"), [
    (lambda tmp: "/proc/romap-out", "No such file or directory"),
    (lambda tmp: (tmp / "file.txt", (tmp / "file.txt").write_text("x"))[0], "File exists"),
])
def test_map_bad_out_folder_is_one_line_error_before_work(  # noqa: PLR0917
        carmen_log, tmp_path, capsys, no_extraction, make_out, reason) -> None:  # noqa: F811
    out = make_out(tmp_path)
    assert main(["map", str(carmen_log), "--out", str(out), "-q"]) == 1
    assert capsys.readouterr().err == (
        f"romap map: error: {out}: cannot create output folder: {reason}\n")


def test_map_bad_model_is_reported_before_extraction(carmen_log, tmp_path, capsys,  # noqa: F811
                                                     no_extraction) -> None:
    model = tmp_path / "model.json"
    model.write_text("[1, 2]")
    assert main(["map", str(carmen_log), "--model", str(model), "--out", str(tmp_path / "o"),
                 "-q"]) == 1
    assert capsys.readouterr().err == (
        f'romap map: error: {model}: not a romap model file (expected "format": '
        '"romap-model")\n')


def test_map_help_names_the_shipped_default_model(capsys) -> None:
    with pytest.raises(SystemExit):
        main(["map", "--help"])
    text = " ".join(capsys.readouterr().out.split())
    assert "default: the default model shipped with romap" in text
    assert "unlabelled" not in text


def test_map_one_scan_log_notes_the_empty_map(tmp_path, capsys) -> None:
    log = tmp_path / "one.log"
    write_flaser(scan_log(corridor_walls(), np.array([[5.0, 0.0, 0.0]])), log)
    assert main(["map", str(log), "--out", str(tmp_path / "o"), "-q"]) == 0
    assert capsys.readouterr().err == (
        f"romap map: note: no segments were extracted from {log}; the map is empty (a segment "
        "must be seen in at least 2 scans)\n")
    assert json.loads((tmp_path / "o" / "map.json").read_text())["segments"] == []
