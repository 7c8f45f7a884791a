"""The log -> hallway maps pipeline on ray-cast logs and the shared Seattle log."""

from __future__ import annotations

import json

import numpy as np
import pytest

from romap.errors import InputError, RomapError
from romap.labels import UNLABELLED, Label
from romap.pipeline import (
    extract_map,
    label_hallways,
    load_log,
    map_log,
    resolve_labeler,
    write_map_json,
)
from romap.scans.fusion import FusionParams
from romap.segment_map import LEFT, NO_HALLWAY, NO_SIDE, RIGHT, SegmentMap
from tests.scans.raycast import corridor_walls, scan_log


def corridor_log(n_beams: int = 361):
    """Out along y = 0.2 and back along y = -0.2 in a 20 m corridor with one recessed door."""
    xs = np.arange(1.0, 19.01, 0.25)
    out = np.stack([xs, np.full(len(xs), 0.2), np.zeros(len(xs))], axis=1)
    back = np.stack([xs[::-1], np.full(len(xs), -0.2), np.full(len(xs), np.pi)], axis=1)
    return scan_log(corridor_walls(), np.vstack([out, back]), n_beams=n_beams, noise=0.005,
                    seed=11)


@pytest.fixture(scope="module")
def log():
    return corridor_log()


class LengthLabeler:
    """A stand-in model: short segments are doors, the rest walls; records what it was given."""

    def __init__(self) -> None:
        self.calls: list[SegmentMap] = []

    def predict(self, seg_map: SegmentMap) -> SegmentMap:
        self.calls.append(seg_map)
        out = seg_map.copy()
        out.labels = np.where(seg_map.lengths < 1.5, Label.DOOR, Label.WALL).astype(np.int8)
        out.marginals = np.eye(3)[out.labels]
        return out


def test_extract_map_finds_the_corridor(log) -> None:
    seg_map = extract_map(log)
    assert seg_map.hallway_ids == [0]
    frame = seg_map.frames[0]
    assert abs(frame.width - 2.0) < 0.05
    assert abs(abs(frame.axis[0]) - 1.0) < 1e-3
    assert abs(frame.origin[1]) < 0.03
    hall = seg_map.hallway(0)
    assert set(np.unique(hall.sides)) <= {LEFT, RIGHT}
    assert np.all(seg_map.sides[seg_map.hallways == NO_HALLWAY] == NO_SIDE)
    # The recessed door: 0.9 m long, 1.1 m from the centre line.
    door = (np.abs(hall.lengths - 0.9) < 0.1) & (np.abs(np.abs(hall.midpoints[:, 1]) - 1.1) < 0.03)
    assert door.sum() == 1
    left_is_positive = frame.axis[0] > 0
    assert hall.sides[door][0] == (LEFT if left_is_positive else RIGHT)
    assert seg_map.support is not None
    assert seg_map.scan_support is not None
    assert np.all(seg_map.scan_support >= 2)


def test_stage_parameters_reach_the_stages(log) -> None:
    seg_map = extract_map(log, fusion=FusionParams(min_scans=10**6))
    assert len(seg_map) == 0
    assert seg_map.hallway_ids == []


def test_map_log_labels_hallways_and_writes_files(log, tmp_path) -> None:
    labeler = LengthLabeler()
    result = map_log(log, tmp_path / "out", labeler)
    assert np.all(result.seg_map.labels[result.seg_map.hallways >= 0] >= 0)
    assert result.map_path.is_file()
    assert result.overview_path.is_file()
    assert [p.name for p in result.hallway_paths] == ["hallway_0.png"]
    assert all(p.stat().st_size > 1000 for p in [result.overview_path, *result.hallway_paths])
    assert len(labeler.calls) == 1
    assert labeler.calls[0].hallway_ids == [0]
    seg_map = result.seg_map
    inside = seg_map.hallways != NO_HALLWAY
    assert np.all(seg_map.labels[inside] >= 0)
    assert np.all(seg_map.labels[~inside] == UNLABELLED)
    doc = json.loads(result.map_path.read_text())
    assert len(doc["segments"]) == len(seg_map)
    assert [h["id"] for h in doc["hallways"]] == [0]
    for seg in doc["segments"]:
        assert (seg["label"] is None) == (seg["hallway"] is None)
        if seg["hallway"] is None:
            assert seg["marginals"] is None  # unlabelled: no made-up probabilities
    formats = pytest.importorskip("romap.io.formats")
    back = formats.read_map(result.map_path)  # the strict reader accepts what we wrote
    np.testing.assert_array_equal(back.labels, seg_map.labels)
    np.testing.assert_array_equal(back.hallways, seg_map.hallways)


def test_resolve_labeler_defaults_to_the_shipped_model(tmp_path) -> None:
    from romap.labeler import Labeler  # noqa: PLC0415

    shipped = resolve_labeler(None)
    assert isinstance(shipped, Labeler)
    assert shipped.weights_ is not None
    shipped.save(tmp_path / "model.json")
    again = resolve_labeler(tmp_path / "model.json")
    np.testing.assert_array_equal(again.weights_, shipped.weights_)


def test_resolve_labeler_passes_objects_through() -> None:
    labeler = LengthLabeler()
    assert resolve_labeler(labeler) is labeler


def test_load_log_errors(tmp_path) -> None:
    with pytest.raises(RomapError):
        load_log(tmp_path)  # a folder is read as a ROS 2 bag: this one is empty
    with pytest.raises(InputError):
        load_log(tmp_path / "missing.log")


def test_shared_seattle_log(logs_dir) -> None:
    seg_map = extract_map(logs_dir / "corrected" / "seattle-corrected.log.gz")
    assert len(seg_map) > 100
    assert len(seg_map.hallway_ids) >= 3
    for h in seg_map.hallway_ids:
        assert 1.0 <= seg_map.frames[h].width <= 3.5
        assert set(np.unique(seg_map.hallway(h).sides)) <= {LEFT, RIGHT}
    lengths = seg_map.hallway(0).lengths
    assert 0.2 < np.median(lengths) < 3.0


def test_map_log_pdf_pictures(log, tmp_path) -> None:
    result = map_log(log, tmp_path, LengthLabeler(), image_format="pdf")
    assert result.overview_path.read_bytes().startswith(b"%PDF")
    assert all(p.read_bytes().startswith(b"%PDF") for p in result.hallway_paths)


def test_default_and_file_models_resolve() -> None:
    defaults = pytest.importorskip("romap.learning.defaults")
    if not defaults.default_model_path().is_file():
        pytest.skip("no default model in this installation")
    assert hasattr(resolve_labeler(None), "predict")
    assert hasattr(resolve_labeler(defaults.default_model_path()), "predict")


def test_label_hallways_leaves_loose_segments_unlabelled(tmp_path) -> None:
    seg_map = SegmentMap.from_arrays([[0, 1], [0, -1], [5, 5]], [[4, 1], [1, -1], [6, 5]],
                                     hallways=[0, 0, NO_HALLWAY], sides=[LEFT, RIGHT, NO_SIDE])
    out = label_hallways(seg_map, LengthLabeler())
    np.testing.assert_array_equal(out.labels, [Label.WALL, Label.DOOR, UNLABELLED])
    assert np.isnan(out.marginals[2]).all()  # written as null
    np.testing.assert_allclose(out.marginals[:2], np.eye(3)[[Label.WALL, Label.DOOR]])
    assert np.all(seg_map.labels == UNLABELLED)  # the input is not changed
    path = tmp_path / "m.json"
    write_map_json(out, path)
    formats = pytest.importorskip("romap.io.formats")
    np.testing.assert_allclose(formats.read_map(path).marginals, out.marginals)


def test_label_hallways_seeds_each_hallway_differently() -> None:
    from romap.pipeline import hallway_seed  # noqa: PLC0415

    seg_map = SegmentMap.from_arrays([[0, 1], [0, -1], [10, 1], [10, -1]],
                                     [[4, 1], [1, -1], [14, 1], [11, -1]],
                                     hallways=[0, 0, 1, 1], sides=[LEFT, RIGHT, LEFT, RIGHT])
    recorded = []

    class Recorder:
        def __init__(self, seed: int) -> None:
            self.seed = seed

        def predict(self, part: SegmentMap) -> SegmentMap:
            recorded.append(self.seed)
            return LengthLabeler().predict(part)

    labeler = Recorder(7)
    label_hallways(seg_map, labeler)
    assert recorded == [hallway_seed(7, 0), hallway_seed(7, 1)]
    assert recorded[0] != recorded[1]
    assert labeler.seed == 7  # the caller's labeller is not changed
    label_hallways(seg_map, Recorder(8))
    assert recorded[2:] != recorded[:2]
    assert hallway_seed(7, 1) == int(np.random.SeedSequence([7, 1]).generate_state(1)[0])
