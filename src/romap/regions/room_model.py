"""The room model shipped with romap (``romap/data/room_model.json``): the RO-Map that labels
rooms and halls, trained on simulated buildings, and how to rebuild it.

Rooms are not hallways: their walls are short pieces seen through a door, furniture stands in
them, a hall holds clutter. The hallway model calls much of that Wall or Door, so room and hall
units get their own model, trained by pseudo-likelihood (``all`` features, prior std
:data:`ROOM_SIGMA`) on the room and hall units of simulated buildings
:data:`TRAINING_SEEDS` (:mod:`romap.sim.room_training`), then the room rules
(:mod:`romap.regions.room_rules`). The rules were chosen by 4-fold cross-validation over
buildings 100-107 and the prior std by 8-fold cross-validation over buildings 100-115
(``benchmarks/room_model_choice.py``); the benchmark's buildings 0-3 were never used for a
choice. Rebuild with
``python -m romap.regions.room_model --out src/romap/data/room_model.json``.
"""

from __future__ import annotations

import argparse
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from romap.errors import RomapError

ROOM_MODEL_FILE = "room_model.json"
#: Prior std of the room model's weights (chosen by cross-validation, module docstring).
ROOM_SIGMA = 0.5
#: Feature set of the room model (:data:`romap.model.FEATURE_SETS`; chosen by the same
#: cross-validation, docs/extraction.md).
ROOM_FEATURES = "all"
#: Train on each unit and a jittered copy (:func:`romap.sim.room_training.with_jittered`).
ROOM_JITTER = False
#: Simulated buildings the shipped room model is trained on.
TRAINING_SEEDS = tuple(range(100, 116))
REBUILD_COMMAND = "python -m romap.regions.room_model --out src/romap/data/room_model.json"


def room_model_path() -> Path:
    """Where the packaged room model lives."""
    from romap.learning.defaults import packaged_model_path  # noqa: PLC0415  (imports the model)

    return packaged_model_path(ROOM_MODEL_FILE)


def default_room_model() -> Any:
    """The packaged room labeller (a :class:`romap.labeler.Labeler`), ready to ``predict``."""
    from romap.learning.defaults import load_packaged_model  # noqa: PLC0415  (the model is heavy)

    return load_packaged_model(ROOM_MODEL_FILE, "room model")


def train_room_model(seeds: Sequence[int] = TRAINING_SEEDS, cache_dir: str | Path | None = None,
                     sigma: float = ROOM_SIGMA,
                     features: str = ROOM_FEATURES,
                     jitter: bool = ROOM_JITTER) -> tuple[Any, int]:
    """A room labeller trained on the room units of buildings ``seeds``, and the unit count."""
    from romap.learning.training import RomapLearner  # noqa: PLC0415
    from romap.sim.room_training import building_maps, room_units, with_jittered  # noqa: PLC0415

    units = [view for m in building_maps(seeds, cache_dir) for view, _ in room_units(m)]
    if jitter:
        units = with_jittered(units)
    if not units:
        msg = "the simulated buildings hold no room or hall with true labels"
        raise RomapError(msg)
    return RomapLearner(features, method="pl", sigma=sigma).fit(units), len(units)


def main(argv: Sequence[str] | None = None) -> None:
    """Rebuild the room model file (see the module docstring)."""
    from romap.learning.model_file import save_trained  # noqa: PLC0415
    from romap.sim.room_training import ROOM_DATA_VERSION  # noqa: PLC0415

    parser = argparse.ArgumentParser(description="Train romap's room model.")
    parser.add_argument("--out", required=True, help="model file to write")
    parser.add_argument("--cache", default=None, help="cache folder of the building maps")
    parser.add_argument("--features", default=ROOM_FEATURES, help="feature set")
    parser.add_argument("--jitter", action=argparse.BooleanOptionalAction, default=ROOM_JITTER,
                        help="also train on a jittered copy of each unit")
    args = parser.parse_args(argv)
    learner, n_units = train_room_model(cache_dir=args.cache, features=args.features,
                                        jitter=args.jitter)
    simulated = {"style": "building", "seeds": list(TRAINING_SEEDS),
                 "data_version": ROOM_DATA_VERSION, "units": n_units,
                 "features": args.features, "jittered_copies": bool(args.jitter),
                 "chosen_by": "8-fold cross-validation over buildings 100-115 "
                              "(benchmarks/room_model_choice.py --seeds 100 ... 115)"}
    save_trained(learner, args.out, files=[], command=REBUILD_COMMAND, simulated=simulated)
    print(f"wrote {args.out}: {n_units} room/hall units, {learner.n_segments_} segments")


if __name__ == "__main__":
    main()
