"""``romap stats``: the published counts of every shared map, JSON output, one-line errors."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from romap.cli import main
from romap.commands.stats import map_stats
from romap.io.paper_format import parse_paper_map

COUNTS = {  # env: segments, W, D, O, hallways (SOURCE.md of the data)
    "a": (63, 30, 19, 14, ["L0", "L1"]),
    "l": (194, 96, 55, 43, ["L0", "L1", "L2"]),
    "n": (46, 23, 8, 15, ["L0", "L1"]),
    "u": (71, 37, 28, 6, ["L0", "L1"]),
}


def test_a_map_report(segments_dir: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["stats", str(segments_dir / "a.map")]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines[0] == "a.map: 63 segments in 2 hallways (L0, L1)"
    assert lines[1] == "true labels: 30 W, 19 D, 14 O"
    assert lines[3].split() == ["hallway", "segments", "width_m", "true_W", "true_D", "true_O"]
    assert [line.split()[0] for line in lines[4:6]] == ["L0", "L1"]
    assert sum(int(line.split()[1]) for line in lines[4:6]) == 63


@pytest.mark.parametrize("env", sorted(COUNTS))
def test_json_counts_of_shared_maps(segments_dir: Path, capsys: pytest.CaptureFixture[str],
                                    env: str) -> None:
    assert main(["stats", "--json", str(segments_dir / f"{env}.map")]) == 0
    stats = json.loads(capsys.readouterr().out)
    n, w, d, o, halls = COUNTS[env]
    assert stats["segments"] == n
    assert stats["true_labels"] == {"W": w, "D": d, "O": o, "none": 0}
    assert [h["hallway"] for h in stats["hallways"]] == halls
    assert sum(h["segments"] for h in stats["hallways"]) == n
    assert all(1.2 < h["width_m"] < 3.0 for h in stats["hallways"])
    assert stats["true_lengths_m"]["D"]["count"] == d
    assert "predicted_labels" not in stats


def test_length_statistics_are_exact() -> None:
    text = ("L0_0: (0,0) -- (0.3,0.4) W\nL0_1: (0,1) -- (0.1,1) W\nL0_2: (1,0) -- (1.1,0) D\n"
            "L1_0: (5,5) -- (5,5.2)\n")
    seg_map = parse_paper_map(text, "s.map", scale=1.0)
    seg_map.labels[:] = [0, 1, 1, 2]
    stats = map_stats(seg_map)
    walls = stats["true_lengths_m"]["W"]
    assert walls["count"] == 2
    assert walls["mean"] == pytest.approx(0.3)
    assert walls["std"] == pytest.approx(np.std([0.5, 0.1]))
    assert (walls["min"], walls["max"]) == (pytest.approx(0.1), pytest.approx(0.5))
    assert stats["true_lengths_m"]["O"] == {"count": 0, "mean": None, "std": None, "min": None,
                                            "max": None}
    assert stats["true_labels"] == {"W": 2, "D": 1, "O": 0, "none": 1}
    assert stats["predicted_labels"] == {"W": 1, "D": 2, "O": 1, "none": 0}
    assert stats["agreement"] == {"compared": 3, "correct": 2}
    assert [h["predicted"]["O"] for h in stats["hallways"]] == [0, 1]


def test_bad_file_is_one_line_exit_1(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    bad = tmp_path / "bad.map"
    bad.write_text("L0_0: (0,0) -- (1,0) W\nL0_1: (0,0) -- (1,0) Q\n")
    assert main(["stats", str(bad)]) == 1
    captured = capsys.readouterr()
    assert captured.out == ""
    assert captured.err == (f"romap stats: error: {bad}:2: segment 'L0_1' has unknown label "
                            "'Q', expected W, D or O\n")


def test_help_gives_defaults_and_units(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit):
        main(["stats", "--help"])
    out = capsys.readouterr().out
    assert "(default: 10.0)" in out and "metres" in out


def test_directory_says_so(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["stats", str(tmp_path)]) == 1
    assert capsys.readouterr().err == (f"romap stats: error: {tmp_path}: is a directory, "
                                       "expected a map file (.map, .json or .csv)\n")


def test_segments_in_no_hallway_are_not_counted_as_a_hallway(tmp_path: Path,
                                                            capsys: pytest.CaptureFixture) -> None:
    from romap.io.json_format import write_json_map  # noqa: PLC0415
    from romap.segment_map import NO_HALLWAY, SegmentMap  # noqa: PLC0415

    seg_map = SegmentMap.from_arrays([[0, 1], [0, -1], [5, 5]], [[4, 1], [1, -1], [6, 5]],
                                     hallways=[0, 0, NO_HALLWAY])
    path = tmp_path / "m.json"
    write_json_map(seg_map, path)
    assert main(["stats", str(path)]) == 0
    first = capsys.readouterr().out.splitlines()[0]
    assert first == "m.json: 3 segments in 1 hallway (L0), 1 in no hallway"
    assert main(["stats", str(path), "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["n_hallways"] == 1 and [h["hallway"] for h in doc["hallways"]] == ["L0", "none"]
