"""Labelled room and hall units from simulated buildings: training data of the room model.

Building ``seed`` (:func:`romap.sim.generate.generate_world` ``("building", seed)``) goes
through the real pipeline as a user's log would (laser simulation, line extraction, fusion,
ray-casting, region finding); the simulator's truth then labels the extracted segments. Each
building's map is cached as a romap JSON map in ``cache_dir`` (the name holds
:data:`ROOM_DATA_VERSION` and the seed), so choosing and training never re-simulate.

:func:`room_units` cuts a map into the labelling units of its rooms and halls (the views
:func:`romap.regions.units.unit_view` gives the model), keeping only segments with a true
label: what :meth:`romap.labeler.Labeler.fit` trains on.

Seeds are split once, before any look at accuracy: training and validation use seeds 100 and
up; seeds 0-2 (the benchmark's) are never used for a choice (``docs/extraction.md``).
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np

from romap.io.formats import read_map, write_map
from romap.regions.units import unit_view
from romap.segment_map import Region, SegmentMap

#: Bump when the simulator or the pipeline change what a cached building map holds.
ROOM_DATA_VERSION = 2
#: Default cache folder of simulated building maps.
DEFAULT_BUILDING_CACHE = Path.home() / ".cache" / "romap" / "sim-buildings"
#: First seed of the training / validation buildings (seeds below are for reporting only).
FIRST_TRAINING_SEED = 100


def simulate_building_map(seed: int) -> SegmentMap:
    """The extracted map of simulated building ``seed`` with regions and true labels."""
    from romap import pipeline  # noqa: PLC0415  (the pipeline imports regions, heavy)
    from romap.sim.generate import generate_world  # noqa: PLC0415
    from romap.sim.laser import simulate_scans  # noqa: PLC0415
    from romap.sim.truth import assign_truth, hit_counts  # noqa: PLC0415

    world = generate_world("building", seed=seed)
    sim = simulate_scans(world, seed=seed)
    found = pipeline.extract_regions(sim.log)
    hits = hit_counts(sim.hits, sim.log.beam_ranges, len(sim.surfaces))
    seg_map, _ = assign_truth(found.seg_map, sim.surfaces, visible=hits > 0)
    return seg_map


def building_map_path(cache_dir: Path, seed: int) -> Path:
    """The cache file of building ``seed``."""
    return cache_dir / f"building-v{ROOM_DATA_VERSION}-seed{seed}.json"


def building_maps(seeds: Sequence[int], cache_dir: str | Path | None = None) -> list[SegmentMap]:
    """The maps of buildings ``seeds``, simulated once and then read from ``cache_dir``."""
    folder = Path(cache_dir) if cache_dir is not None else DEFAULT_BUILDING_CACHE
    folder.mkdir(parents=True, exist_ok=True)
    maps = []
    for seed in seeds:
        path = building_map_path(folder, seed)
        if not path.is_file():
            write_map(simulate_building_map(seed), path)
        maps.append(read_map(path))
    return maps


def room_units(seg_map: SegmentMap) -> list[tuple[SegmentMap, Region]]:
    """The labelling units of the map's rooms and halls with their regions, segments without
    truth left out."""
    units = []
    for region in seg_map.region_table.values():
        if region.kind == "hallway":
            continue
        _, view = unit_view(seg_map, region)
        keep = np.flatnonzero(view.true_labels >= 0)
        if len(keep):
            units.append((view.subset(keep), region))
    return units
