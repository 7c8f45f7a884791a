"""Labelled training maps from randomised simulated hallways, generated once and cached.

World ``i`` of a training set is :func:`romap.sim.randomised.randomised_world` ``(seed + i)``.
It goes through the real pipeline, as a user's log would: laser simulation, the CARMEN log
written and read back, line extraction, fusion, hallway finding; then the simulator's truth
labels the extracted segments (:func:`romap.sim.demo.extract_with_truth`). Segments outside
the hallway or matching no true surface are dropped (training needs every segment labelled).

Each world's map is cached as a romap JSON map in ``cache_dir`` under a name that holds every
input (:data:`SIM_DATA_VERSION`, world seed, length), so a training fold never re-simulates.
"""

from __future__ import annotations

import sys
import tempfile
from collections.abc import Sequence
from dataclasses import replace
from pathlib import Path

import numpy as np

from romap.errors import RomapError
from romap.io.formats import read_map, write_map
from romap.segment_map import NO_HALLWAY, SegmentMap

#: Bump when the generator or the pipeline change what a cached world map holds.
SIM_DATA_VERSION = 1
#: Hallway length of training worlds (metres): a fold's cost grows with the segments.
SIM_LENGTH = 30.0
#: Default cache folder of simulated training maps.
DEFAULT_SIM_CACHE = Path.home() / ".cache" / "romap" / "sim-train"


def world_map_path(cache_dir: Path, seed: int, length: float = SIM_LENGTH) -> Path:
    """The cache file of world ``seed``."""
    return cache_dir / f"random-v{SIM_DATA_VERSION}-seed{seed}-len{length:g}.json"


def simulate_training_map(seed: int, length: float = SIM_LENGTH) -> SegmentMap:
    """The labelled hallway map of randomised world ``seed`` (real pipeline, simulator truth)."""
    from romap.sim.demo import extract_with_truth  # noqa: PLC0415  (simulation on demand)
    from romap.sim.randomised import randomised_world  # noqa: PLC0415
    from romap.sim.run import simulate_to_dir  # noqa: PLC0415

    world = randomised_world(seed, hallway_length=(length, length))
    with tempfile.TemporaryDirectory(prefix="romap-sim-") as tmp:
        files = simulate_to_dir(world, tmp, seed=seed, picture=None)
        seg_map, _ = extract_with_truth(world, files)
    keep = (seg_map.hallways != NO_HALLWAY) & (seg_map.true_labels >= 0)
    return replace(seg_map.subset(keep), source=world.name)


def simulated_training_maps(n_worlds: int, *, seed: int = 0, cache_dir: str | Path | None = None,
                            length: float = SIM_LENGTH, progress: bool = False
                            ) -> list[SegmentMap]:
    """The hallways of worlds ``seed .. seed + n_worlds - 1``, from the cache when there."""
    if n_worlds < 0:
        msg = f"the number of simulated worlds must be >= 0, got {n_worlds}"
        raise RomapError(msg)
    cache = Path(cache_dir) if cache_dir is not None else DEFAULT_SIM_CACHE
    cache.mkdir(parents=True, exist_ok=True)
    from tqdm import tqdm  # noqa: PLC0415

    out: list[SegmentMap] = []
    for i in tqdm(range(n_worlds), desc="simulated worlds", unit="world", disable=not progress,
                  file=sys.stderr):
        path = world_map_path(cache, seed + i, length)
        if path.is_file():
            seg_map = read_map(path)
        else:
            seg_map = simulate_training_map(seed + i, length)
            write_map(seg_map, path)
        seg_map = replace(seg_map, source=f"sim:random-{seed + i}")
        out.extend(h for h in seg_map.split_hallways() if len(h))
    return out


def take_share(sim_maps: Sequence[SegmentMap], weight: float, n_real_segments: int
               ) -> list[SegmentMap]:
    """The first simulated hallways whose segments add up to ``weight`` times the real ones
    (all of them when there are too few): the sim weight as a share of the training set."""
    if not (weight >= 0 and np.isfinite(weight)):
        msg = f"the simulated-data weight must be a finite number >= 0, got {weight}"
        raise RomapError(msg)
    target = weight * n_real_segments
    out, total = [], 0
    for m in sim_maps:
        if total >= target:
            break
        out.append(m)
        total += len(m)
    return out
