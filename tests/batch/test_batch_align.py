"""``romap batch --align``: each log is aligned before it is mapped, as ``romap map --align``."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np
import pytest

from romap.align.drift import DriftParams, drift_log
from romap.cli import main
from romap.io.carmen_writer import write_carmen
from romap.io.logs import read_log
from romap.pipeline import map_log
from tests.batch import helpers

pytest.importorskip("small_gicp")
pytest.importorskip("gtsam")


@pytest.fixture(scope="module")
def drifted_log(tmp_path_factory: pytest.TempPathFactory) -> Path:
    base = tmp_path_factory.mktemp("drifted")
    clean = read_log(helpers.write_sim_log(base / "clean", 0))
    drifted = drift_log(clean, DriftParams(scale_error=0.05, heading_bias=np.radians(3.0)))
    path = base / "drifted.log"
    write_carmen(drifted, path, header="drifted simulated log", host="test")
    return path


def test_batch_align_maps_the_aligned_log(drifted_log: Path, tmp_path: Path, capsys) -> None:
    out_plain, out_aligned = tmp_path / "plain", tmp_path / "aligned"
    assert main(["batch", str(drifted_log), "--out", str(out_plain), "-q"]) == 0
    assert main(["batch", str(drifted_log), "--out", str(out_aligned), "--align", "-q"]) == 0
    plain = json.loads((out_plain / "summary.json").read_text())["logs"][0]
    aligned = json.loads((out_aligned / "summary.json").read_text())["logs"][0]
    # Aligning first makes the scans agree with their map; without it they do not.
    assert aligned["alignment_score"] > plain["alignment_score"] + 0.05
    assert aligned["warnings"] == [] and "warnings" in (out_aligned / "summary.csv").read_text()
    # identical to `romap map --align` on the same log
    alone = map_log(str(drifted_log), tmp_path / "alone", align=True)
    assert (out_aligned / "drifted" / "map.json").read_bytes() == alone.map_path.read_bytes()
    # --resume does not take a map made without --align for one made with it
    main(["batch", str(drifted_log), "--out", str(out_plain), "--align", "--resume", "-q"])
    redone = json.loads((out_plain / "summary.json").read_text())["logs"][0]
    assert not redone["resumed"] and redone["alignment_score"] == aligned["alignment_score"]
    capsys.readouterr()


def test_batch_align_without_the_extra_is_one_line(drifted_log: Path, tmp_path: Path,
                                                    monkeypatch, capsys) -> None:
    monkeypatch.setitem(sys.modules, "gtsam", None)  # as if not installed
    status = main(["batch", str(drifted_log), "--out", str(tmp_path / "out"), "--align", "-q"])
    err = capsys.readouterr().err.strip().splitlines()
    assert status == 1 and len(err) == 1 and "pip install 'romap[slam]'" in err[0]
    assert not (tmp_path / "out").exists()
