"""``romap extract`` on a synthetic CARMEN log and on bad input."""

from __future__ import annotations

import json

import pytest

from romap.cli import main
from tests.scans.raycast import write_flaser
from tests.test_pipeline import corridor_log


@pytest.fixture(scope="module")
def carmen_log(tmp_path_factory):
    path = tmp_path_factory.mktemp("logs") / "corridor.log.gz"
    write_flaser(corridor_log(), path)
    return path


def test_extract_writes_map_and_plot(carmen_log, tmp_path, capsys) -> None:
    out = tmp_path / "map.json"
    plot = tmp_path / "map.png"
    assert main(["extract", str(carmen_log), "--out", str(out), "--plot", str(plot)]) == 0
    doc = json.loads(out.read_text())
    assert len(doc["hallways"]) == 1
    assert abs(doc["hallways"][0]["width"] - 2.0) < 0.05
    assert any(seg["hallway"] == 0 for seg in doc["segments"])
    assert plot.stat().st_size > 1000
    printed = capsys.readouterr().out
    assert "1 hallways" in printed
    assert str(out) in printed


def test_extract_missing_log_is_one_line_error(tmp_path, capsys) -> None:
    missing = tmp_path / "nope.log"
    assert main(["extract", str(missing), "--out", str(tmp_path / "m.json"), "-q"]) == 1
    err = capsys.readouterr().err.strip()
    assert err.startswith("romap extract: error:")
    assert str(missing) in err
    assert "\n" not in err
    assert not (tmp_path / "m.json").exists()


def test_extract_bad_plot_extension(carmen_log, tmp_path, capsys) -> None:
    code = main(["extract", str(carmen_log), "--out", str(tmp_path / "m.json"), "--plot",
                 str(tmp_path / "m.txt"), "-q"])
    assert code == 1
    assert "extension" in capsys.readouterr().err


def test_extract_malformed_log(tmp_path, capsys) -> None:
    bad = tmp_path / "bad.log"
    bad.write_text("FLASER 3 1.0 2.0\n")
    assert main(["extract", str(bad), "--out", str(tmp_path / "m.json"), "-q"]) == 1
    err = capsys.readouterr().err
    assert f"{bad}:1:" in err
