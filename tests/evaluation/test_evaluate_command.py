"""``romap evaluate`` in-process: tables on stdout, the JSON document, the plot, bad input."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from romap.cli import main
from romap.io.paper_format import format_paper_map
from tests.evaluation.synthetic import synthetic_environments


@pytest.fixture
def map_dir(tmp_path: Path) -> Path:
    folder = tmp_path / "maps"
    folder.mkdir()
    for env in synthetic_environments(3, seed=7, hallways=1):
        (folder / f"{env.name}.map").write_text(format_paper_map(env.hallways[0], scale=1.0))
    return folder


def test_evaluate_baselines_json_and_plot(map_dir: Path, tmp_path: Path,
                                          capsys: pytest.CaptureFixture[str]) -> None:
    out, png = tmp_path / "out.json", tmp_path / "eval.png"
    status = main(["evaluate", str(map_dir), "--features", "--baselines", "majority", "logreg",
                   "--scale", "1", "--json", str(out), "--plot", str(png), "--quiet"])
    assert status == 0
    text = capsys.readouterr().out
    assert "Table 1" in text and "Table 2 [majority]" in text and "e2" in text
    doc = json.loads(out.read_text())
    assert doc["feature_sets"] == {}
    assert set(doc["baselines"]) == {"majority", "logreg"}
    entry = doc["baselines"]["majority"]
    assert set(entry["per_environment"]) == {"e0", "e1", "e2"}
    assert sum(map(sum, entry["confusion"])) == sum(
        len(e.hallways[0]) for e in synthetic_environments(3, seed=7, hallways=1))
    assert {"pooled_accuracy", "seconds"} <= set(entry)
    assert png.stat().st_size > 1000


def test_evaluate_bad_input(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["evaluate", str(tmp_path / "nope"), "--quiet"]) == 1
    err = capsys.readouterr().err
    assert err.startswith("romap evaluate: error: ") and "no such directory" in err
    assert err.count("\n") == 1
    assert main(["evaluate", str(tmp_path), "--seeds", "0"]) == 1
    assert "--seeds must be at least 1" in capsys.readouterr().err
    assert main(["evaluate", str(tmp_path), "--features", "--baselines"]) == 1
    assert "nothing to evaluate" in capsys.readouterr().err


def test_evaluate_romap_feature_set_serial_equals_parallel(map_dir: Path, tmp_path: Path,
                                                           capsys: pytest.CaptureFixture[str]
                                                           ) -> None:
    docs = []
    for jobs in ("1", "2"):
        out = tmp_path / f"out{jobs}.json"
        status = main(["evaluate", str(map_dir), "--features", "lengths+neighbors",
                       "--baselines", "--scale", "1", "--jobs", jobs, "--seeds", "2",
                       "--json", str(out), "--quiet"])
        assert status == 0
        docs.append(json.loads(out.read_text()))
    assert "Table 2 [lengths+neighbors]" in capsys.readouterr().out
    first, second = (d["feature_sets"]["lengths+neighbors"] for d in docs)
    for key in ("pooled_accuracy", "per_environment", "confusion", "pooled_accuracy_per_seed"):
        assert first[key] == second[key]
    assert first["pooled_accuracy"] > 0.8
    assert docs[0]["settings"]["romap"]["sigma"] > 0
