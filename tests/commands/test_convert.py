"""``romap convert``: any format to any other; the shared maps survive a round trip."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

from romap.cli import main
from romap.io import read_map


@pytest.mark.parametrize("env", ["a", "l", "n", "u"])
@pytest.mark.parametrize("middle", [".json", ".csv"])
def test_map_to_middle_to_map(segments_dir: Path, tmp_path: Path,
                              capsys: pytest.CaptureFixture[str], env: str, middle: str) -> None:
    source = segments_dir / f"{env}.map"
    assert main(["convert", str(source), str(tmp_path / f"{env}{middle}")]) == 0
    assert main(["convert", str(tmp_path / f"{env}{middle}"), str(tmp_path / "b.map")]) == 0
    original, again = read_map(source), read_map(tmp_path / "b.map")
    assert again.ids == original.ids
    np.testing.assert_array_equal(again.true_labels, original.true_labels)
    np.testing.assert_array_equal(again.hallways, original.hallways)
    np.testing.assert_allclose(again.starts, original.starts, rtol=0, atol=1e-9)
    np.testing.assert_allclose(again.ends, original.ends, rtol=0, atol=1e-9)
    # the paper's own numbers come back character for character
    assert _numbers(tmp_path / "b.map") == _numbers(source)
    assert capsys.readouterr().out.splitlines()[-1] == (f"wrote {len(original)} segments to "
                                                        f"{tmp_path / 'b.map'}")


def _numbers(path: Path) -> list[list[float]]:
    return [[float(v) for v in re.findall(r"[-+]?\d*\.?\d+(?:e[-+]?\d+)?", line.split(":")[1])]
            for line in path.read_text().splitlines() if line.strip()]


def test_scale_flag(tmp_path: Path) -> None:
    (tmp_path / "m.map").write_text("L0_0:  (0,0) -- (0.5,0) W\n")
    assert main(["convert", "--scale", "2", str(tmp_path / "m.map"), str(tmp_path / "m.json")]) == 0
    assert read_map(tmp_path / "m.json").lengths[0] == pytest.approx(1.0)


def test_predicted_labels_to_paper_format(tmp_path: Path) -> None:
    (tmp_path / "m.csv").write_text("id,x1,y1,x2,y2,hallway,true_label,label\n"
                                    "L0_0,0,0,1,0,0,W,D\n")
    assert main(["convert", "--predicted", str(tmp_path / "m.csv"), str(tmp_path / "m.map")]) == 0
    assert (tmp_path / "m.map").read_text() == "L0_0:  (0,0) -- (0.1,0) D\n"


@pytest.mark.parametrize(
    ("name", "content", "reason"),
    [("in.json", '{"format": "romap-map", "version": 4, "segments": []}',
      "{path}:1: unsupported romap map version 4, this romap reads versions 1, 2, 3"),
     ("in.txt", "", "{path}: unknown map file extension '.txt', expected one of .map, .json, "
      ".csv"),
     ("in.csv", "id,x1,y1,x2,y2\na,0,0,1,0\na,0,0,2,0\n",
      "{path}:3: duplicate segment id 'a' (first on line 2)")],
)
def test_bad_input_exit_1_one_line(tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                   name: str, content: str, reason: str) -> None:
    path = tmp_path / name
    path.write_text(content)
    assert main(["convert", str(path), str(tmp_path / "out.json")]) == 1
    err = capsys.readouterr().err
    assert err == f"romap convert: error: {reason.format(path=path)}\n"
    assert not (tmp_path / "out.json").exists()


def test_note_on_labels_a_map_file_leaves_out(tmp_path: Path,
                                              capsys: pytest.CaptureFixture[str]) -> None:
    source = tmp_path / "m.csv"
    source.write_text("id,x1,y1,x2,y2,hallway,true_label,label\nL0_0,0,0,1,0,0,W,D\n")
    out = tmp_path / "m.map"
    assert main(["convert", str(source), str(out)]) == 0
    assert out.read_text() == "L0_0:  (0,0) -- (0.1,0) W\n"
    assert capsys.readouterr().err == (f"romap convert: note: {out}: a .map file holds one label "
                                       "column: wrote the true labels, left out the predicted "
                                       "ones (--predicted writes those instead)\n")
    assert main(["convert", "--predicted", str(source), str(out)]) == 0
    assert capsys.readouterr().err == (f"romap convert: note: {out}: a .map file holds one label "
                                       "column: wrote the predicted labels, left out the true "
                                       "ones\n")
    assert main(["convert", str(out), str(tmp_path / "again.map")]) == 0  # nothing left out
    assert capsys.readouterr().err == ""


def test_predicted_only_for_map_output(tmp_path: Path,
                                       capsys: pytest.CaptureFixture[str]) -> None:
    source = tmp_path / "m.map"
    source.write_text("L0_0:  (0,0) -- (0.5,0) W\n")
    assert main(["convert", "--predicted", str(source), str(tmp_path / "m.json")]) == 1
    assert capsys.readouterr().err == ("romap convert: error: --predicted applies only when "
                                       "writing a .map file, not .json (which keeps both label "
                                       "columns)\n")
    assert not (tmp_path / "m.json").exists()


def test_segments_without_hallway_are_refused(tmp_path: Path,
                                              capsys: pytest.CaptureFixture[str]) -> None:
    source = tmp_path / "m.csv"
    source.write_text("id,x1,y1,x2,y2,hallway\na,0,0,1,0,0\nb,0,1,1,1,\n")
    out = tmp_path / "m.map"
    assert main(["convert", str(source), str(out)]) == 1
    assert capsys.readouterr().err == (f"romap convert: error: {out}: 1 segment has no hallway; "
                                       "the .map format needs one (write .json instead)\n")
    assert not out.exists()
