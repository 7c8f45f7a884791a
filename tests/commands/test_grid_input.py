"""``romap map`` and ``romap extract`` on occupancy grids: map_server YAML and bare images."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from romap import pipeline
from romap.cli import main
from romap.grids.floorplan import generate_floorplan
from romap.grids.read import read_grid
from romap.grids.render import render_floorplan
from romap.grids.write import grid_pixels, write_map_server
from tests.grids.images import write_png
from tests.test_pipeline import LengthLabeler


@pytest.fixture(scope="module")
def grid_yaml(tmp_path_factory: pytest.TempPathFactory) -> Path:
    grid = render_floorplan(generate_floorplan("offices", seed=11), resolution=0.1)
    return write_map_server(grid, tmp_path_factory.mktemp("grid") / "office.yaml")


def test_map_on_a_map_server_grid(grid_yaml: Path, tmp_path: Path, monkeypatch, capsys) -> None:
    monkeypatch.setattr(pipeline, "resolve_labeler", lambda model: LengthLabeler())
    out = tmp_path / "out"
    assert main(["map", str(grid_yaml), "--out", str(out)]) == 0
    names = sorted(p.name for p in out.iterdir())
    assert {"map.json", "regions.json", "overview.png"} <= set(names)
    assert any(n.startswith("hallway_") for n in names)
    doc = json.loads((out / "map.json").read_text())
    labelled = [s["label"] for s in doc["segments"] if s["hallway"] is not None]
    assert labelled and set(labelled) <= {"W", "D"}
    regions = json.loads((out / "regions.json").read_text())
    kinds = [r["kind"] for r in regions["regions"]]
    assert kinds.count("hallway") >= 1 and kinds.count("room") >= 5
    assert regions["doorways"] and regions["grid"]["resolution"] == 0.1
    assert "rooms" in capsys.readouterr().out


def test_extract_on_a_bare_image(grid_yaml: Path, tmp_path: Path, capsys) -> None:
    grid = read_grid(grid_yaml)
    image = write_png(tmp_path / "floor.png", grid_pixels(grid))
    out, plot = tmp_path / "floor.json", tmp_path / "floor.svg"
    assert main(["extract", str(image), "--resolution", "0.1", "--out", str(out),
                 "--plot", str(plot)]) == 0
    doc = json.loads(out.read_text())
    starts = np.array([s["start"] for s in doc["segments"]])
    # Same walls as from the YAML, shifted by the YAML's origin (the image sits at 0, 0).
    yaml_out = tmp_path / "yaml.json"
    assert main(["extract", str(grid_yaml), "--out", str(yaml_out), "-q"]) == 0
    yaml_starts = np.array([s["start"] for s in json.loads(yaml_out.read_text())["segments"]])
    assert np.allclose(np.sort(starts - 0.0, axis=0),
                       np.sort(yaml_starts - np.array(grid.origin), axis=0))
    assert plot.is_file() and "segments" in capsys.readouterr().out


@pytest.mark.parametrize(("extra", "reason"), [
    ([], "needs its scale: give --resolution"),
    (["--resolution", "0"], "resolution must be a positive"),
    (["--resolution", "-1"], "resolution must be a positive"),
    (["--resolution", "0.05", "--laser", "1"], "--laser read(s) robot logs"),
])
def test_bad_grid_input_is_one_line(grid_yaml: Path, tmp_path: Path, capsys, extra: list[str],
                                    reason: str) -> None:
    image = grid_yaml.with_suffix(".pgm")
    out = tmp_path / "out"
    assert main(["map", str(image), "--out", str(out), *extra]) == 1
    err = capsys.readouterr().err.strip()
    assert reason in err and str(image) in err and "\n" not in err
    assert not out.exists() or not any(out.iterdir())


def test_yaml_naming_a_missing_image_writes_nothing(tmp_path: Path, capsys) -> None:
    yaml_path = tmp_path / "m.yaml"
    yaml_path.write_text("image: gone.pgm\nresolution: 0.05\n")
    out = tmp_path / "m.json"
    assert main(["extract", str(yaml_path), "--out", str(out)]) == 1
    err = capsys.readouterr().err.strip()
    assert "no such image file" in err and str(yaml_path) in err
    assert not out.exists()
    assert main(["extract", "run.log", "--resolution", "0.05", "--out", str(out)]) == 1
    assert "--resolution is for occupancy-grid images" in capsys.readouterr().err
