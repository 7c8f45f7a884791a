"""``romap map``: a log to a labelled map, hallway pictures and an overview."""

from __future__ import annotations

import json

import numpy as np

from romap import pipeline
from romap.cli import main
from tests.commands.test_extract import carmen_log  # noqa: F401  (fixture)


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
    assert "1 hallways, labels:" in captured.out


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
    assert seen == [str(model_file)]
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
