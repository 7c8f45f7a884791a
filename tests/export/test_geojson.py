"""GeoJSON export: geometry, properties, outlines, and refusal of non-finite numbers."""

from __future__ import annotations

import json

import numpy as np
import pytest

from romap.errors import RomapError
from romap.export import export_map
from romap.export.geojson import map_to_geojson
from romap.labels import UNLABELLED
from romap.segment_map import Region
from tests.export.maps import small_hallway


def test_every_segment_is_a_linestring_with_its_labels(tmp_path) -> None:
    seg_map = small_hallway()
    out = tmp_path / "m.geojson"
    export_map(seg_map, out)
    doc = json.loads(out.read_text())
    assert doc["type"] == "FeatureCollection"
    lines = [f for f in doc["features"] if f["geometry"]["type"] == "LineString"]
    assert [f["properties"]["id"] for f in lines] == seg_map.ids
    first = lines[1]
    assert first["geometry"]["coordinates"] == [[2.0, 1.1], [2.9, 1.1]]
    assert first["properties"]["label"] == "Door"
    assert first["properties"]["true_label"] == "Door"
    assert first["properties"]["side"] == "left"
    assert first["properties"]["marginals"] == pytest.approx(
        {"Wall": 0.1, "Door": 0.8, "Other": 0.1})
    assert lines[6]["properties"]["label"] == "Door"
    assert lines[6]["properties"]["true_label"] == "Other"
    assert first["properties"]["length_m"] == pytest.approx(0.9)


def test_hallway_outline_polygon_contains_every_member() -> None:
    doc = map_to_geojson(small_hallway())
    polygons = [f for f in doc["features"] if f["geometry"]["type"] == "Polygon"]
    assert len(polygons) == 1
    ring = np.array(polygons[0]["geometry"]["coordinates"][0])
    assert np.array_equal(ring[0], ring[-1])
    assert ring[:, 0].min() == pytest.approx(0.0) and ring[:, 0].max() == pytest.approx(6.0)
    assert ring[:, 1].min() == pytest.approx(-1.1) and ring[:, 1].max() == pytest.approx(1.1)
    assert polygons[0]["properties"]["kind"] == "hallway"


def test_regions_replace_hallway_rectangles_and_unlabelled_have_null_marginals() -> None:
    seg_map = small_hallway()
    seg_map.labels[:] = UNLABELLED
    seg_map.regions = np.array([0, 0, 0, 0, 0, 0, 1])
    seg_map.region_table = {
        0: Region(0, "hallway", np.array([[0, -1.2], [6, -1.2], [6, 1.2], [0, 1.2]]), hallway=0),
        1: Region(1, "room", np.array([[0, 2], [1, 2], [1, 3]]))}
    doc = map_to_geojson(seg_map)
    kinds = [f["properties"]["kind"] for f in doc["features"]
             if f["geometry"]["type"] == "Polygon"]
    assert kinds == ["hallway", "room"]
    lines = [f for f in doc["features"] if f["geometry"]["type"] == "LineString"]
    assert all(f["properties"]["marginals"] is None for f in lines)
    assert [f["properties"]["region"] for f in lines] == [0] * 6 + [1]


def test_non_finite_coordinates_are_refused_and_nothing_written(tmp_path) -> None:
    seg_map = small_hallway()
    seg_map.starts[0, 0] = np.inf
    out = tmp_path / "bad.geojson"
    with pytest.raises(RomapError, match="non-finite"):
        export_map(seg_map, out)
    assert list(tmp_path.iterdir()) == []
