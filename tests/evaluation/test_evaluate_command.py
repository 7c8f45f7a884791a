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


def test_sklearn_baselines_skipped_with_a_note(map_dir: Path, monkeypatch: pytest.MonkeyPatch,
                                               capsys: pytest.CaptureFixture[str]) -> None:
    from romap.evaluation import methods  # noqa: PLC0415

    monkeypatch.setattr(methods, "sklearn_available", lambda: False)
    assert methods.available_baselines() == (["majority"], ["gbt", "logreg"])
    assert main(["evaluate", str(map_dir), "--features", "--scale", "1", "--quiet"]) == 0
    captured = capsys.readouterr()
    assert "baseline 'gbt' skipped, scikit-learn is not installed" in captured.err
    assert "majority" in captured.out and "gbt" not in captured.out


def test_evaluate_nested_sigma(map_dir: Path, tmp_path: Path,
                               capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "nested.json"
    assert main(["evaluate", str(map_dir), "--features", "lengths", "--baselines", "--scale",
                 "1", "--nested-sigma", "0.5", "3", "--json", str(out), "--quiet"]) == 0
    assert "nested choice [lengths]" in capsys.readouterr().out
    doc = json.loads(out.read_text())
    chosen = doc["feature_sets"]["lengths"]["chosen_per_fold"]
    assert set(chosen) == {"e0", "e1", "e2"}
    assert all(c[0] in {"sigma=0.5", "sigma=3"} for c in chosen.values())
    assert doc["settings"]["nested_sigma"] == [0.5, 3.0]
    assert main(["evaluate", str(map_dir), "--nested-sigma", "0", "--quiet"]) == 1


def test_output_paths_checked_before_the_run(map_dir: Path, tmp_path: Path,
                                             capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["evaluate", str(map_dir), "--json", str(tmp_path), "--quiet"]) == 1
    assert "is a directory" in capsys.readouterr().err
    assert main(["evaluate", str(map_dir), "--plot", str(tmp_path / "x.gif"), "--quiet"]) == 1
    assert "unknown file type '.gif'" in capsys.readouterr().err
    assert main(["train", str(map_dir), "--out", str(tmp_path), "--quiet"]) == 1
    assert "is a directory" in capsys.readouterr().err
    blocked = tmp_path / "file"
    blocked.write_text("")
    assert main(["train", str(map_dir), "--scale", "1", "--out", str(blocked / "m.json"),
                 "--quiet"]) == 1
    assert "cannot write" in capsys.readouterr().err


def test_evaluate_nested_sigma_needs_three_environments(tmp_path: Path,
                                                        capsys: pytest.CaptureFixture[str]
                                                        ) -> None:
    folder = tmp_path / "two"
    folder.mkdir()
    for env in synthetic_environments(2, seed=7, hallways=1):
        (folder / f"{env.name}.map").write_text(format_paper_map(env.hallways[0], scale=1.0))
    assert main(["evaluate", str(folder), "--features", "lengths", "--baselines",
                 "--nested-sigma", "1", "10", "--scale", "1", "--quiet"]) == 1
    assert capsys.readouterr().err == (
        "romap evaluate: error: --nested-sigma needs at least 3 environments (one to test, two "
        f"to validate the choice on), {folder} has 2\n")


@pytest.mark.parametrize("flag", ["--json", "--plot"])
def test_evaluate_unwritable_output_fails_before_the_run(map_dir: Path, tmp_path: Path,
                                                         capsys: pytest.CaptureFixture[str],
                                                         monkeypatch: pytest.MonkeyPatch,
                                                         flag: str) -> None:
    from romap.commands import evaluate  # noqa: PLC0415

    def refuse(*args, **kwargs):
        raise AssertionError("the run started")

    monkeypatch.setattr(evaluate, "cross_validate", refuse)
    out = "/proc/e.json" if flag == "--json" else "/proc/romap/e.png"
    assert main(["evaluate", str(map_dir), "--features", "--baselines", "majority", flag, out,
                 "--scale", "1", "--quiet"]) == 1
    assert capsys.readouterr().err == (
        f"romap evaluate: error: {out}: cannot write in /proc: No such file or directory\n")
    blocker = tmp_path / "file"
    blocker.write_text("x")
    out = str(blocker / "sub" / "e.json")
    assert main(["evaluate", str(map_dir), "--features", "--baselines", "majority", "--json",
                 out, "--scale", "1", "--quiet"]) == 1
    assert capsys.readouterr().err == (
        f"romap evaluate: error: {out}: cannot write: {blocker} is not a folder\n")
