"""The grid path end to end: every free cell and segment in a region, regions.json and the
picture written, files read back the way a user's map arrives."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from romap.grids.floorplan import generate_floorplan
from romap.grids.mapping import extract_grid_map
from romap.grids.plot import plot_grid_map
from romap.grids.regions_file import FORMAT, write_regions
from romap.grids.render import render_floorplan
from romap.grids.write import write_map_server
from romap.segment_map import NO_REGION


@pytest.fixture(scope="module")
def found(tmp_path_factory: pytest.TempPathFactory):
    grid = render_floorplan(generate_floorplan("hall", seed=4), resolution=0.1)
    return extract_grid_map(write_map_server(grid, tmp_path_factory.mktemp("g") / "m.yaml"))


def test_every_free_cell_and_segment_has_a_region(found) -> None:
    assert np.all(found.cells[found.grid.free] != NO_REGION)
    assert np.all(found.cells[~found.grid.free] == NO_REGION)
    assert found.seg_map.regions is not None
    assert np.mean(found.seg_map.regions != NO_REGION) > 0.99
    kinds = {r.kind for r in found.seg_map.region_table.values()}
    assert kinds == {"hallway", "room", "hall"}


def test_regions_file_and_picture(found, tmp_path: Path) -> None:
    write_regions(found, tmp_path / "regions.json")
    doc = json.loads((tmp_path / "regions.json").read_text())
    assert doc["format"] == FORMAT and doc["version"] == 1
    free_area = found.grid.free.sum() * found.grid.resolution ** 2
    assert sum(r["area"] for r in doc["regions"]) == pytest.approx(free_area, rel=1e-3)
    assert {tuple(d["regions"]) for d in doc["doorways"]} <= {
        (a, b) for a in found.seg_map.region_table for b in found.seg_map.region_table}
    for suffix in (".png", ".svg"):
        plot_grid_map(found, tmp_path / f"map{suffix}", title="t")
        assert (tmp_path / f"map{suffix}").stat().st_size > 1000
