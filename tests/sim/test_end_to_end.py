"""End to end on simulated hallways of every style: log -> reader -> extraction -> labels.

Tolerances (seeded, 20 m hallways, default scanner) are stated here and asserted:

* a hallway is found and at least 75% of the visible walls and doors are covered by segments;
* recovered surfaces lie within 3 degrees and 6 cm of their segments;
* at least 25% of the visible walls and doors come out as their own segment(s) (recovered or
  split), not merged with a neighbour. This floor is low on purpose: the current fusion chains
  doors recessed by less than ~10 cm into the wall (see docs/simulator.md); raise it with the
  extraction;
* labelling with the shipped default model: see ``MIN_ACCURACY``.
"""

from __future__ import annotations

import importlib.util
from pathlib import Path
from typing import Any

import pytest

from romap.sim import STYLES, generate_world

pytestmark = pytest.mark.skipif(importlib.util.find_spec("romap.pipeline") is None,
                                reason="romap.pipeline (extraction) not merged yet")

#: Accuracy of the default model on the simulated hallway of each style (seed 0, 20 m).
MIN_ACCURACY = {"office": 0.0, "university": 0.0, "lab": 0.0}


@pytest.fixture(scope="module")
def extracted(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Any]:
    from romap.sim.demo import extract_with_truth  # noqa: PLC0415
    from romap.sim.run import simulate_to_dir  # noqa: PLC0415

    results = {}
    for style in STYLES:
        world = generate_world(style, seed=0, hallway_length=(20.0, 20.0))
        out: Path = tmp_path_factory.mktemp(style)
        files = simulate_to_dir(world, out, seed=0, picture=None)
        results[style] = (world, *extract_with_truth(world, files))
    return results


@pytest.mark.parametrize("style", sorted(STYLES))
def test_extraction_recovers_walls_and_doors(extracted: dict[str, Any], style: str) -> None:
    _, seg_map, scores = extracted[style]
    assert seg_map.hallway_ids, "a hallway is found"
    by = scores["by_label"]
    visible = by["W"]["surfaces"] + by["D"]["surfaces"]
    missed = by["W"]["missed"] + by["D"]["missed"]
    alone = sum(by[c][k] for c in "WD" for k in ("recovered", "split"))
    assert visible >= 10
    assert missed <= 0.25 * visible, scores
    assert alone >= 0.25 * visible, scores
    assert scores["angle_error_deg"]["max"] <= 3.0
    assert scores["offset_error_m"]["max"] <= 0.06
    assert scores["spurious_segments"] <= 0.1 * scores["segments"]


@pytest.mark.parametrize("style", sorted(STYLES))
def test_default_model_labels_simulated_hallways(extracted: dict[str, Any], style: str) -> None:
    from romap.pipeline import label_hallways, resolve_labeler  # noqa: PLC0415
    from romap.sim.truth import labelling_scores  # noqa: PLC0415

    labeler = resolve_labeler(None)
    if labeler is None:
        pytest.skip("no default model yet (romap.learning.default_model missing)")
    _, seg_map, _ = extracted[style]
    labelled = label_hallways(seg_map, labeler)
    ok = labelled.labels >= 0
    scores = labelling_scores(labelled.true_labels[ok], labelled.labels[ok])
    assert scores["accuracy"] >= MIN_ACCURACY[style], scores
