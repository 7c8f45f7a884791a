"""``romap train`` in-process, the model file's training record, and the packaged default."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from romap.cli import main
from romap.io.paper_format import format_paper_map, read_paper_map
from romap.labeler import Labeler
from romap.learning.data import expand_paths, load_training_maps
from romap.learning.defaults import default_model, default_model_info, default_model_path
from romap.learning.model_file import read_training_record
from tests.evaluation.synthetic import synthetic_environments, synthetic_hallway


@pytest.fixture
def map_dir(tmp_path: Path) -> Path:
    folder = tmp_path / "maps"
    folder.mkdir()
    for env in synthetic_environments(2, seed=3, hallways=1):
        (folder / f"{env.name}.map").write_text(format_paper_map(env.hallways[0], scale=1.0))
    return folder


@pytest.mark.parametrize("method", ["pl", "mcmc"])
def test_train_writes_a_loadable_model_with_record(map_dir: Path, tmp_path: Path,
                                                   method: str,
                                                   capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "model.json"
    status = main(["train", str(map_dir), "--features", "lengths+neighbors", "--method", method,
                   "--scale", "1", "--seed", "4", "--out", str(out)])
    assert status == 0
    captured = capsys.readouterr()
    assert "2 file(s)" in captured.out and "train" in captured.err  # progress bar on stderr
    doc = json.loads(out.read_text())
    assert doc["format_version"] == 1 and doc["romap_version"]
    record = read_training_record(out)
    assert record["files"] == ["e0.map", "e1.map"]
    assert record["method"] == method and record["features"] == "lengths+neighbors"
    assert record["command"].startswith("romap train ") and "--seed 4" in record["command"]
    assert (record["mcmc"] is None) == (method == "pl")
    labeler = Labeler.load(out)
    np.testing.assert_allclose(labeler.weights_, doc["model"]["weights"])
    test = synthetic_hallway(np.random.default_rng(9))
    assert labeler.predict(test).labels.shape == (len(test),)


def test_train_bad_input(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["train", str(tmp_path / "none"), "--out", str(tmp_path / "m.json")]) == 1
    assert "no such file or directory" in capsys.readouterr().err
    (tmp_path / "empty").mkdir()
    assert main(["train", str(tmp_path / "empty"), "--out", str(tmp_path / "m.json")]) == 1
    assert "no .map or .json" in capsys.readouterr().err
    unlabelled = tmp_path / "u.map"
    unlabelled.write_text("L0_0:  (0,0) -- (0.1,0)\n")
    assert main(["train", str(unlabelled), "--out", str(tmp_path / "m.json")]) == 1
    err = capsys.readouterr().err
    assert "have no true label" in err and err.count("\n") == 1
    assert main(["train", str(unlabelled), "--sigma", "0", "--out", "x.json"]) == 1
    assert "--sigma must be positive" in capsys.readouterr().err


def test_load_training_maps_splits_hallways(map_dir: Path) -> None:
    maps, files = load_training_maps([map_dir], scale=1.0)
    assert [f.name for f in files] == ["e0.map", "e1.map"]
    assert len(maps) == 2 and all(m.has_truth for m in maps)
    assert expand_paths([files[0]]) == [files[0]]


def test_default_model_ships_and_labels() -> None:
    assert default_model_path().is_file()
    info = default_model_info()
    assert info["files"] == ["a.map", "l.map", "n.map", "u.map"]
    assert info["command"].startswith("romap train ")
    labeler = default_model()
    hall = synthetic_hallway(np.random.default_rng(1))
    pred = labeler.predict(hall)
    assert pred.marginals.shape == (len(hall), 3)


def test_default_model_is_what_the_command_rebuilds(segments_dir: Path, tmp_path: Path) -> None:
    """Rerunning the recorded command (inputs from the shared data) rebuilds the shipped model.

    The pseudo-likelihood start is a convex optimum and must match closely. MCMC weights pass
    through random chains: last-bit differences (BLAS threading, CPU) can change samples, so
    they are compared within Monte Carlo noise and by the labels they give. If this fails after
    a model change, the shipped model is stale: rerun ``training.command``.
    """
    info = default_model_info()
    args = info["command"].split()[1:]
    args[args.index("--out") + 1] = str(tmp_path / "again.json")
    args[1] = str(segments_dir)
    assert main([*args, "--quiet"]) == 0
    shipped, again = default_model(), Labeler.load(tmp_path / "again.json")
    np.testing.assert_allclose(read_training_record(tmp_path / "again.json")["pl_weights"],
                               info["pl_weights"], atol=1e-4)
    tolerance = 1e-4 if info["method"] == "pl" else 0.3  # a convex optimum, or MC noise
    np.testing.assert_allclose(again.weights_, shipped.weights_, atol=tolerance)
    seg_map = read_paper_map(segments_dir / "l.map")
    agree = np.mean(again.predict(seg_map).labels == shipped.predict(seg_map).labels)
    assert agree >= 0.97, f"stale default model; rerun: {info['command']}"


def test_train_from_json_maps(tmp_path: Path) -> None:
    formats = pytest.importorskip("romap.io.formats")
    folder = tmp_path / "json"
    folder.mkdir()
    for env in synthetic_environments(2, seed=5, hallways=1):
        formats.write_map(env.hallways[0], folder / f"{env.name}.json")
    out = tmp_path / "m.json"
    assert main(["train", str(folder), "--features", "lengths", "--out", str(out),
                 "--quiet"]) == 0
    assert read_training_record(out)["files"] == ["e0.json", "e1.json"]


def test_train_refuses_one_environment_twice(map_dir: Path, tmp_path: Path,
                                             capsys: pytest.CaptureFixture[str]) -> None:
    formats = pytest.importorskip("romap.io.formats")
    formats.write_map(read_paper_map(map_dir / "e0.map", 1.0), map_dir / "e0.json")
    out = tmp_path / "m.json"
    assert main(["train", str(map_dir), "--scale", "1", "--out", str(out), "--quiet"]) == 1
    assert capsys.readouterr().err == (
        f"romap train: error: {map_dir / 'e0.map'}: same environment as {map_dir / 'e0.json'} "
        "(same name); give only one of them\n")
    e1 = map_dir / "e1.map"
    assert main(["train", str(e1), str(e1), "--scale", "1", "--out", str(out), "--quiet"]) == 1
    assert capsys.readouterr().err == f"romap train: error: {e1}: given twice\n"
    assert not out.exists()
