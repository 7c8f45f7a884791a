"""Foxglove export: the MCAP holds one SceneUpdate that decodes back to the map's lines."""

from __future__ import annotations

import pytest

from romap.export import export_map
from tests.export.maps import small_hallway

pytest.importorskip("foxglove", reason="the Foxglove SDK (romap[foxglove]) is not installed")
mcap_reader = pytest.importorskip("mcap.reader", reason="the mcap package is not installed")
decoder = pytest.importorskip("mcap_protobuf.decoder",
                              reason="mcap-protobuf-support is not installed")


def _decoded(path):
    with path.open("rb") as handle:
        reader = mcap_reader.make_reader(handle, decoder_factories=[decoder.DecoderFactory()])
        return list(reader.iter_decoded_messages())


def test_scene_update_decodes_to_labelled_line_lists(tmp_path) -> None:
    out = tmp_path / "map.mcap"
    export_map(small_hallway(), out)
    messages = _decoded(out)
    assert len(messages) == 1
    schema, channel, _, scene = messages[0]
    assert schema.name == "foxglove.SceneUpdate"
    assert channel.topic == "/romap/map"
    entities = {e.id: e for e in scene.entities}
    # the one true Other is predicted Door: no Other entity
    assert set(entities) == {"segments/Wall", "segments/Door", "regions", "text"}
    walls = entities["segments/Wall"].lines[0]
    assert len(walls.points) == 2 * 4  # four Wall segments, two points each
    assert (walls.points[0].x, walls.points[0].y) == (0.0, 1.0)
    doors = entities["segments/Door"].lines[0]
    assert len(doors.points) == 2 * 3
    assert doors.color.r > 0.5 > doors.color.g
    assert entities["segments/Door"].frame_id == "map"
    assert len(entities["regions"].lines) == 1
    texts = [t.text for t in entities["text"].texts]
    assert "hallway 0" in texts and "L0_1" in texts


def test_overwrites_atomically_and_leaves_no_temporary_file(tmp_path) -> None:
    out = tmp_path / "map.mcap"
    out.write_bytes(b"old")
    export_map(small_hallway(), out)
    assert out.read_bytes()[:8] != b"old"
    assert [p.name for p in tmp_path.iterdir()] == ["map.mcap"]
