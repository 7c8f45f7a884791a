"""``romap plot``: a picture per shared map, bad extensions and files rejected in one line."""

from __future__ import annotations

from pathlib import Path

import pytest

from romap.cli import main


@pytest.mark.parametrize("env", ["a", "u"])
def test_plots_shared_maps(segments_dir: Path, tmp_path: Path,
                           capsys: pytest.CaptureFixture[str], env: str) -> None:
    out = tmp_path / f"{env}.png"
    assert main(["plot", str(segments_dir / f"{env}.map"), "--out", str(out)]) == 0
    assert out.read_bytes()[:4] == b"\x89PNG"
    assert capsys.readouterr().out == f"wrote {out}\n"


def test_svg_from_json_with_predictions(tmp_path: Path) -> None:
    (tmp_path / "m.csv").write_text(
        "id,x1,y1,x2,y2,hallway,true_label,label,p_wall,p_door,p_other\n"
        "L0_0,0,0,3,0,0,W,W,0.9,0.05,0.05\nL0_1,3,0,3.9,0,0,D,W,0.6,0.3,0.1\n"
        "L0_2,0,2,4,2,0,W,W,1,0,0\n")
    out = tmp_path / "m.svg"
    assert main(["plot", str(tmp_path / "m.csv"), "-o", str(out), "--confidence",
                 "--title", "demo"]) == 0
    text = out.read_text()
    assert text.startswith("<?xml") and "1 mistake of 3" in text and "demo" in text


def test_bad_extension_and_bad_map(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    good = tmp_path / "m.map"
    good.write_text("L0_0:  (0,0) -- (0.5,0) W\n")
    assert main(["plot", str(good), "--out", str(tmp_path / "m.gif")]) == 1
    assert capsys.readouterr().err == (f"romap plot: error: {tmp_path / 'm.gif'}: unknown "
                                       "picture extension '.gif', expected one of .png, "
                                       ".svg, .pdf\n")
    bad = tmp_path / "bad.map"
    bad.write_text("L0_0:  (0,0) -- (0.5,inf) W\n")
    assert main(["plot", str(bad), "--out", str(tmp_path / "m.png")]) == 1
    assert capsys.readouterr().err == (f"romap plot: error: {bad}:1: segment 'L0_0' has a "
                                       "non-finite coordinate\n")
    assert not (tmp_path / "m.png").exists()


@pytest.mark.parametrize(
    ("flag", "reason"),
    [("--no-truth", "--no-truth leaves nothing to draw: this map has no predicted labels"),
     ("--confidence", "--confidence needs marginals, and this map has none")],
)
def test_flags_the_map_cannot_honour(tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                     flag: str, reason: str) -> None:
    truth_only = tmp_path / "m.map"
    truth_only.write_text("L0_0:  (0,0) -- (0.5,0) W\nL0_1:  (0,0.2) -- (0.5,0.2) W\n")
    out = tmp_path / "m.png"
    assert main(["plot", str(truth_only), "--out", str(out), flag]) == 1
    assert capsys.readouterr().err == f"romap plot: error: {truth_only}: {reason}\n"
    assert not out.exists()
