"""``romap doors`` and the export side of ``romap convert``, end to end."""

from __future__ import annotations

import json

from romap.cli import main
from romap.io.json_format import write_json_map
from tests.export.maps import small_hallway


def test_doors_prints_csv_and_writes_json(tmp_path, capsys) -> None:
    path = tmp_path / "m.json"
    write_json_map(small_hallway(), path)
    assert main(["doors", str(path)]) == 0
    out = capsys.readouterr().out.splitlines()
    assert out[0].startswith("id,centre_x") and len(out) == 4
    assert main(["doors", str(path), "--truth", "--out", str(tmp_path / "d.json")]) == 0
    assert len(json.loads((tmp_path / "d.json").read_text())["doors"]) == 2


def test_doors_refuses_a_map_without_predictions(tmp_path, capsys) -> None:
    seg_map = small_hallway()
    seg_map.labels[:] = -1
    seg_map.marginals = None
    path = tmp_path / "m.json"
    write_json_map(seg_map, path)
    assert main(["doors", str(path)]) == 1
    err = capsys.readouterr().err
    assert "no predicted labels" in err and "--truth" in err and len(err.splitlines()) == 1


def test_convert_to_geojson(tmp_path, capsys) -> None:
    path = tmp_path / "m.json"
    write_json_map(small_hallway(), path)
    assert main(["convert", str(path), str(tmp_path / "m.geojson")]) == 0
    doc = json.loads((tmp_path / "m.geojson").read_text())
    assert len(doc["features"]) == 8
    assert main(["convert", str(path), str(tmp_path / "m.geojson"), "--predicted"]) == 1
