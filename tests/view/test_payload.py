"""The page's map document: segments as stored, hallway outlines in the hallway's frame."""

from __future__ import annotations

import numpy as np

from romap.segment_map import HallwayFrame, SegmentMap
from romap.view.payload import hallway_outlines, map_payload


def test_outline_is_the_segments_extent_in_the_hallway_frame() -> None:
    c, s = np.cos(0.3), np.sin(0.3)
    axis, normal = np.array([c, s]), np.array([-s, c])
    uv_a = np.array([[0.0, 1.0], [2.0, -1.0]])
    uv_b = np.array([[1.5, 1.2], [4.0, -0.8]])
    origin = np.array([5.0, -2.0])
    to_xy = lambda uv: origin + uv[:, :1] * axis + uv[:, 1:] * normal  # noqa: E731
    seg_map = SegmentMap.from_arrays(to_xy(uv_a), to_xy(uv_b), hallways=[0, 0],
                                     frames={0: HallwayFrame(tuple(origin), tuple(axis), 2.0)})
    (outline,) = hallway_outlines(seg_map)
    expected = to_xy(np.array([[0.0, -1.0], [4.0, -1.0], [4.0, 1.2], [0.0, 1.2]]))
    np.testing.assert_allclose(outline["outline"], expected, atol=1e-4)


def test_payload_fields() -> None:
    seg_map = SegmentMap.from_arrays([[0, 0], [1, 0]], [[0, 3], [1, 4]], hallways=[0, -1],
                                     true_labels=[1, -1])
    predicted = seg_map.copy()
    predicted.labels[:] = [0, -1]
    predicted.marginals = np.array([[0.7, 0.2, 0.1], [1 / 3, 1 / 3, 1 / 3]])
    doc = map_payload(seg_map, predicted, ["1"], name="m.json", fingerprint="f")
    first, second = doc["segments"]
    assert first["truth"] == "D" and first["label"] == "W" and first["length"] == 3.0
    assert second["hallway"] is None and second["truth"] is None and second["label"] is None
    assert first["marginals"] == [0.7, 0.2, 0.1]
    assert doc["suggestions"] == ["1"] and doc["fingerprint"] == "f"
