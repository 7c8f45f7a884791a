"""``romap map --pictures``: all pictures, the overview only, or none; the map is the same."""

from __future__ import annotations

import argparse

import pytest

from romap import cli, pipeline
from romap.cli import main
from tests.commands.test_extract import carmen_log  # noqa: F401  (fixture)


@pytest.mark.parametrize(("pictures", "expected"), [
    ("all", ["hallway_0.png", "map.json", "overview.png"]),
    ("overview", ["map.json", "overview.png"]),
    ("none", ["map.json"]),
])
def test_pictures_choose_the_files_and_leave_the_map_alone(carmen_log, tmp_path,  # noqa: F811
                                                            pictures, expected) -> None:
    out = tmp_path / pictures
    assert main(["map", str(carmen_log), "--out", str(out), "--pictures", pictures, "-q"]) == 0
    # the run's manifest (romap.io.output_set) is there too, whatever pictures were drawn
    assert sorted(p.name for p in out.iterdir()) == sorted([*expected, ".romap-manifest.json"])
    reference = tmp_path / "reference"
    if pictures != "all":
        main(["map", str(carmen_log), "--out", str(reference), "-q", "--pictures", "none"])
        assert (out / "map.json").read_bytes() == (reference / "map.json").read_bytes()


def test_map_log_rejects_an_unknown_choice(carmen_log, tmp_path) -> None:  # noqa: F811
    with pytest.raises(ValueError, match="pictures must be one of all, overview, none"):
        pipeline.map_log(carmen_log, tmp_path, pictures="some")


def test_command_offers_the_pipeline_choices() -> None:
    parser = cli.build_parser("map")
    sub = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    action = next(a for a in sub.choices["map"]._actions if a.dest == "pictures")
    assert tuple(action.choices) == pipeline.PICTURE_CHOICES
