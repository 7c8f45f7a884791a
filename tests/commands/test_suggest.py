"""``romap suggest``: ids one a line, the same ranking as the library, clear errors."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from romap.active import rank_segments
from romap.cli import main
from romap.io import write_map
from romap.learning.defaults import default_model
from romap.pipeline import label_hallways
from tests.evaluation.synthetic import synthetic_hallway


def test_suggest_prints_ranked_ids(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    seg_map = synthetic_hallway(np.random.default_rng(8))
    seg_map.true_labels[:3] = -1  # the others keep their true labels
    seg_map.true_labels[5] = -1
    write_map(seg_map, tmp_path / "m.json")
    assert main(["suggest", str(tmp_path / "m.json"), "--n", "3"]) == 0
    printed = capsys.readouterr().out.split()
    expected = rank_segments(label_hallways(seg_map, default_model()), 3)
    assert printed == [seg_map.ids[i] for i in expected]
    assert set(printed) <= {"0", "1", "2", "5"}
    assert main(["suggest", str(tmp_path / "m.json"), "--n", "9"]) == 0
    captured = capsys.readouterr()
    assert len(captured.out.split()) == 4 and "only 4 segment(s)" in captured.err


def test_suggest_errors(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["suggest", str(tmp_path / "none.json")]) == 1
    err = capsys.readouterr().err
    assert "none.json" in err and err.count("\n") == 1
    assert main(["suggest", str(tmp_path / "none.json"), "--n", "0"]) == 1
    assert "--n must be at least 1" in capsys.readouterr().err
