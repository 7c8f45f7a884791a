"""Evidence for simulated training data: the paper's maps alone against maps + simulated.

In one run, for two learners with every other setting equal (features ``all``,
pseudo-likelihood, σ = 1.0, the plain sampler):

* ``paper``: trained on the shared maps only (the shipped default's recipe);
* ``paper+sim``: the shared maps plus randomised simulated hallways, the sim weight chosen
  inside each training set by nested leave-one-environment-out (``SimMixedLearner``).

it prints (1) 4-fold leave-one-environment-out pooled accuracy on the shared maps, (2) the
wide-door stress test (the same folds, test Doors stretched ``--stretch`` x, as
``stress_wide_doors.py``), (3) the simulator's ``university`` style, seeds 0-3, 30 m, labelled
by models trained on all four maps: segment accuracy and doors found (half their length under
segments labelled Door, as ``romap demo`` counts). No number here selects anything: the sim
weight is chosen by the inner folds only.

Run: ``PYTHONPATH=src python benchmarks/sim_training_eval.py --sim 40 --sim-cache DIR``
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
import warnings
from pathlib import Path

for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import numpy as np  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))

from stress_wide_doors import stretch_doors  # noqa: E402

from romap.inference.convergence import SamplerConvergenceWarning  # noqa: E402
from romap.io import read_map  # noqa: E402
from romap.labels import Label  # noqa: E402
from romap.learning.sim_data import simulated_training_maps  # noqa: E402
from romap.learning.sim_mixing import SIM_WEIGHT_CANDIDATES, SimMixedLearner  # noqa: E402
from romap.learning.training import RomapLearner  # noqa: E402
from romap.pipeline import label_hallways  # noqa: E402

SHARED = Path(__file__).resolve().parents[1] / ".." / "shared" / "data" / "radish-segments"


def learners(sim_maps, sigma: float, features: list[str], recipes: list[str]) -> dict:
    """``recipe[features]`` -> factory (the plain name for the ``all`` features)."""
    out = {}
    for f in features:
        suffix = "" if f == "all" else f"[{f}]"
        if "paper" in recipes:
            out[f"paper{suffix}"] = lambda f=f: RomapLearner(f, sigma=sigma)
        if "paper+sim" in recipes:
            out[f"paper+sim{suffix}"] = lambda f=f: SimMixedLearner(
                sim_maps, nested=SIM_WEIGHT_CANDIDATES, features=f, sigma=sigma)
    return out


def score(out, totals: dict) -> None:
    ok = (out.true_labels >= 0) & (out.labels >= 0)
    door = ok & (out.true_labels == Label.DOOR)
    totals["right"] += int(np.sum(out.labels[ok] == out.true_labels[ok]))
    totals["total"] += int(ok.sum())
    totals["doors"] += int(door.sum())
    totals["doors_found"] += int(np.sum(out.labels[door] == Label.DOOR))


def line(name: str, t: dict) -> str:
    return (f"{name:10} pooled {100 * t['right'] / t['total']:5.1f}% ({t['right']}/{t['total']}),"
            f" door segments labelled Door {100 * t['doors_found'] / max(t['doors'], 1):5.1f}% "
            f"({t['doors_found']}/{t['doors']})")


def loeo(maps: dict, make: dict, stretch: float) -> None:
    for name, factory in make.items():
        plain = dict.fromkeys(("right", "total", "doors", "doors_found"), 0)
        stressed = dict(plain)
        chosen = []
        for env, test in maps.items():
            learner = factory().fit([m for e, m in maps.items() if e != env])
            chosen.append(f"{env}:{getattr(learner, 'weight', 0):g}")
            score(learner.predict(test), plain)
            score(learner.predict(stretch_doors(test, stretch)), stressed)
        print(f"LOEO   {line(name, plain)}", flush=True)
        print(f"stress {line(name, stressed)}  (sim weight per fold {' '.join(chosen)})",
              flush=True)


def university(maps: dict, make: dict, seeds: range, save: Path | None = None) -> None:
    from romap.sim import generate_world  # noqa: PLC0415
    from romap.sim.demo import extract_with_truth, object_detection  # noqa: PLC0415
    from romap.sim.run import simulate_to_dir  # noqa: PLC0415

    worlds = []
    with tempfile.TemporaryDirectory() as tmp:
        for seed in seeds:
            world = generate_world("university", seed=seed, hallway_length=(30.0, 30.0))
            files = simulate_to_dir(world, Path(tmp) / str(seed), seed=seed, picture=None)
            worlds.append((world, files, extract_with_truth(world, files)[0]))
        for name, factory in make.items():
            learner = factory().fit(list(maps.values()))
            if save is not None:  # the model trained on all four maps, for seed_agreement.py
                save.mkdir(parents=True, exist_ok=True)
                learner.save(save / f"{name}.json")
            totals = dict.fromkeys(("right", "total", "doors", "doors_found"), 0)
            found = visible = 0
            for world, files, seg_map in worlds:
                out = label_hallways(seg_map, learner)
                score(out, totals)
                labelled = out.subset(out.labels >= 0)
                doors = object_detection(world, files, labelled).get("D", {})
                found += doors.get("detected", 0)
                visible += doors.get("visible", 0)
            print(f"univ   {line(name, totals)}; door objects found {found}/{visible} "
                  f"(sim weight {getattr(learner, 'weight', 0):g})", flush=True)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--sim", type=int, default=40)
    ap.add_argument("--sim-cache", type=Path, default=None)
    ap.add_argument("--sigma", type=float, default=1.0)
    ap.add_argument("--stretch", type=float, default=1.8)
    ap.add_argument("--segments", type=Path, default=SHARED)
    ap.add_argument("--skip", nargs="*", default=[], choices=("loeo", "university"))
    ap.add_argument("--features", nargs="+", default=["all"], help="feature sets to compare")
    ap.add_argument("--recipes", nargs="+", default=["paper", "paper+sim"],
                    choices=("paper", "paper+sim"))
    ap.add_argument("--save-models", type=Path, default=None,
                    help="write each learner trained on all maps (the university step) here")
    args = ap.parse_args()
    warnings.simplefilter("ignore", SamplerConvergenceWarning)  # accuracy runs, seeded
    t0 = time.perf_counter()
    maps = {p.stem: read_map(p) for p in sorted(args.segments.glob("*.map"))}
    sim_maps = simulated_training_maps(args.sim, cache_dir=args.sim_cache)
    print(f"{len(sim_maps)} simulated hallways, {sum(len(m) for m in sim_maps)} segments; "
          f"real {sum(len(m) for m in maps.values())} segments", flush=True)
    make = learners(sim_maps, args.sigma, args.features, args.recipes)
    if "loeo" not in args.skip:
        loeo(maps, make, args.stretch)
    if "university" not in args.skip:
        university(maps, make, range(4), args.save_models)
    print(f"total {time.perf_counter() - t0:.0f} s")


if __name__ == "__main__":
    main()
