"""End to end on simulated hallways of every style: log -> reader -> extraction -> labels.

Tolerances (seeded, 20 m hallways, default scanner) are stated here and asserted:

* a hallway is found and at least 75% of the visible walls and doors are covered by segments;
* recovered surfaces lie within 3 degrees and 6 cm of their segments;
* over both seeds of a style, at least 30% of the visible walls and doors come out as their own
  segment(s) (recovered or split), not merged with a neighbour. This floor is low on purpose:
  fusion may chain doors recessed by less than ~10 cm into the wall (measured pooled: office
  87%, university 81%, lab 61%; an earlier fusion gave 38%, 61%, 52%);
* labelling with the shipped default model: segment accuracy, see ``MIN_ACCURACY``; objects
  found (half a surface's length under segments predicted with its label), pooled over both
  seeds: walls at least 60% in every style, doors at least 40% in ``office``. Measured: walls
  22/24, 18/20, 14/20 and doors 19/21, 3/11, 6/11 (office, university, lab). University doors
  are the paper's hard case (wide double doors in deep recesses, labelled Other by a model
  trained on the paper's maps); lab doors are nearly flush and merge into the walls.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pytest

from romap.pipeline import label_hallways, resolve_labeler
from romap.sim import STYLES, generate_world
from romap.sim.demo import extract_with_truth, object_detection
from romap.sim.run import simulate_to_dir
from romap.sim.truth import labelling_scores

#: Pooled accuracy floor of the default model on the two simulated hallways (seeds 0 and 1,
#: 20 m) of each style. Measured: office 100.0% (54 segments), university 86.4% (44; the wide,
#: deep double doors are labelled Other, as in the paper's hardest building), lab 89.9% (79).
#: Floors a few points under those measurements (the runs are seeded and deterministic; the
#: margin absorbs changes of the numba/BLAS build, not of romap's behaviour).
#: The one-hallway styles (the building style has its own tests in test_building.py).
HALLWAY_STYLES = sorted(name for name, st in STYLES.items() if st.layout == "hallway")
MIN_ACCURACY = {"office": 0.95, "university": 0.80, "lab": 0.84}
SEEDS = (0, 1)


@pytest.fixture(scope="module")
def extracted(tmp_path_factory: pytest.TempPathFactory) -> dict[tuple[str, int], Any]:
    results = {}
    for style in HALLWAY_STYLES:
        for seed in SEEDS:
            world = generate_world(style, seed=seed, hallway_length=(20.0, 20.0))
            out: Path = tmp_path_factory.mktemp(f"{style}{seed}")
            files = simulate_to_dir(world, out, seed=seed, picture=None)
            results[style, seed] = (world, *extract_with_truth(world, files), files)
    return results


@pytest.mark.parametrize("seed", SEEDS)
@pytest.mark.parametrize("style", HALLWAY_STYLES)
def test_extraction_recovers_walls_and_doors(extracted: dict[tuple[str, int], Any], style: str,
                                             seed: int) -> None:
    _, seg_map, scores, _ = extracted[style, seed]
    assert seg_map.hallway_ids, "a hallway is found"
    by = scores["by_label"]
    visible = by["W"]["surfaces"] + by["D"]["surfaces"]
    missed = by["W"]["missed"] + by["D"]["missed"]
    assert visible >= 10
    assert missed <= 0.25 * visible, scores
    assert scores["angle_error_deg"]["max"] <= 3.0
    assert scores["offset_error_m"]["max"] <= 0.06
    assert scores["spurious_segments"] <= 0.1 * scores["segments"]


@pytest.mark.parametrize("style", HALLWAY_STYLES)
def test_walls_and_doors_are_kept_apart(extracted: dict[tuple[str, int], Any],
                                        style: str) -> None:
    visible = alone = 0
    for seed in SEEDS:
        by = extracted[style, seed][2]["by_label"]
        visible += by["W"]["surfaces"] + by["D"]["surfaces"]
        alone += sum(by[c][k] for c in "WD" for k in ("recovered", "split"))
    assert alone >= 0.3 * visible, (alone, visible)


@pytest.mark.parametrize("style", HALLWAY_STYLES)
def test_default_model_labels_simulated_hallways(extracted: dict[tuple[str, int], Any],
                                                 style: str) -> None:
    labeler = resolve_labeler(None)
    assert labeler is not None, "romap ships a default model"
    confusion = np.zeros((3, 3), dtype=int)
    for seed in SEEDS:
        _, seg_map, _, _ = extracted[style, seed]
        labelled = label_hallways(seg_map, labeler)
        # the hallway's segments: rooms seen through open doors are regions of their own now,
        # whose walls the hallway styles' truth calls Other (seen from the corridor)
        ok = (labelled.labels >= 0) & (labelled.hallways >= 0)
        scores = labelling_scores(labelled.true_labels[ok], labelled.labels[ok])
        confusion += np.array(scores["confusion"])
    accuracy = np.trace(confusion) / confusion.sum()
    assert accuracy >= MIN_ACCURACY[style], confusion.tolist()


@pytest.mark.parametrize("style", HALLWAY_STYLES)
def test_default_model_finds_walls_and_doors(extracted: dict[tuple[str, int], Any],
                                             style: str) -> None:
    labeler = resolve_labeler(None)
    assert labeler is not None, "romap ships a default model"
    found = {"W": [0, 0], "D": [0, 0]}
    for seed in SEEDS:
        world, seg_map, _, files = extracted[style, seed]
        labelled = label_hallways(seg_map, labeler)
        det = object_detection(world, files, labelled.subset(labelled.labels >= 0))
        for code, counts in found.items():
            counts[0] += det[code]["detected"]
            counts[1] += det[code]["visible"]
    assert found["W"][0] >= 0.6 * found["W"][1], found
    if style == "office":
        assert found["D"][0] >= 0.4 * found["D"][1], found
