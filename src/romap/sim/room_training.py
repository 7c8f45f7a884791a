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
from dataclasses import replace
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
#: Jitter of :func:`jittered`: std of the turn (rad) and of the shift along the normal (m).
JITTER_ANGLE = float(np.deg2rad(2.0))
JITTER_OFFSET = 0.03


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


def jittered(unit: SegmentMap, rng: np.random.Generator, angle: float = JITTER_ANGLE,
             offset: float = JITTER_OFFSET) -> SegmentMap:
    """A copy of ``unit`` whose segments are turned about their midpoints by N(0, ``angle``)
    and shifted along their normals by N(0, ``offset``): simulated walls are straight, real
    ones come in pieces a few degrees and centimetres apart. Labels and groups are kept."""
    n = len(unit)
    mids, half = unit.midpoints, 0.5 * (unit.ends - unit.starts)
    turn = rng.normal(0.0, angle, n)
    c, s = np.cos(turn), np.sin(turn)
    half = np.stack([c * half[:, 0] - s * half[:, 1], s * half[:, 0] + c * half[:, 1]], axis=1)
    length = np.maximum(np.hypot(half[:, 0], half[:, 1]), 1e-12)
    normal = np.stack([-half[:, 1], half[:, 0]], axis=1) / length[:, None]
    mids = mids + rng.normal(0.0, offset, n)[:, None] * normal
    return replace(unit, starts=mids - half, ends=mids + half)


def with_jittered(units: Sequence[SegmentMap], seed: int = 0) -> list[SegmentMap]:
    """``units`` followed by one :func:`jittered` copy of each (one seeded stream)."""
    rng = np.random.default_rng(seed)
    return [*units, *(jittered(u, rng) for u in units)]
