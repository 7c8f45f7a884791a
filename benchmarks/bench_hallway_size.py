"""Labelling time against the size of one hallway: must be linear (issue 15 item 5).

Run from the repository root: ``python benchmarks/bench_hallway_size.py [--quick]``. One synthetic
hallway (the tests' factory: walls at ±1 m with recessed doors and clutter, about 0.6 m of
hallway per segment) of 1,000 ... 10,000 segments is labelled by the numba kernel with a model
whose sub-models and pseudo-likelihood weights were fitted on three 100-segment hallways. A
side is cut into Wall objects of at most ``MAX_WALL_EXTENT`` metres (romap.model.wall_groups),
so a Wall flip moves one bounded group; the model sampled is exactly that model. Prints ms per
sweep and the ratio to the 1,000-segment hallway (target: 10,000 segments <= 12x), and as its
last line one JSON object. Timings are minimum CPU times over 7 round-robin repeats of 20
sweeps from random labels (the first, compiling, call is excluded). A second table times the
whole sampler (``romap.inference.gibbs``: instances, neighbour pairs, Wall groups, 2 chains x 100
sweeps, marginals and R-hat) on the 1,000- and 10,000-segment hallways, minimum CPU of 3.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from pathlib import Path

for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import numpy as np  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
sys.path[:0] = [str(ROOT / "src"), str(ROOT)]

from tests.model.factories import synthetic_map  # noqa: E402

from romap.inference import gibbs  # noqa: E402
from romap.inference.kernel import KernelSweeper  # noqa: E402
from romap.learning import fit_pseudo_likelihood  # noqa: E402
from romap.model import RomapModel, build_instances  # noqa: E402
from romap.model.wall_groups import MAX_WALL_EXTENT  # noqa: E402


def fitted(features: str = "all") -> RomapModel:
    rng = np.random.default_rng(42)
    train = [synthetic_map(rng, 100) for _ in range(3)]
    model = RomapModel.from_feature_set(features).fit_submodels(train)
    model.weights = fit_pseudo_likelihood(model, train)
    return model


def prepared(model: RomapModel, n: int, sweeps: int) -> tuple:
    """A compiled sweeper on an ``n``-segment hallway, random labels and uniforms."""
    inst = build_instances(synthetic_map(np.random.default_rng(n), n))[0]
    sweeper = KernelSweeper(model, inst)
    rng = np.random.default_rng(0)
    labels = rng.integers(0, 3, inst.n)
    uniforms = rng.random((sweeps, inst.n))
    sweeper(labels.copy(), uniforms[:1])  # compile or load the cache
    return sweeper, labels, uniforms, inst.n_groups


def _timed(sweeper: KernelSweeper, labels: np.ndarray, uniforms: np.ndarray) -> float:
    """CPU seconds of one run (the machine is shared: wall time also counts other users)."""
    t0 = time.process_time()
    sweeper(labels.copy(), uniforms)
    return time.process_time() - t0


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--quick", action="store_true", help="sizes 1,000 and 10,000 only")
    args = parser.parse_args()
    sizes = [1000, 10000] if args.quick else [1000, 2000, 5000, 10000]
    model = fitted()
    print(f"one hallway of n segments, 'all' features, Wall objects of <= {MAX_WALL_EXTENT:g} m")
    print("  segments  Wall groups  ms/sweep (CPU)  ratio to 1,000")
    cases = [prepared(model, n, 20) for n in sizes]
    best = [float("inf")] * len(sizes)
    for _ in range(7):  # round robin: a busy spell of the shared machine hits every size
        for i, (sweeper, labels, uniforms, _) in enumerate(cases):
            best[i] = min(best[i], _timed(sweeper, labels, uniforms) / len(uniforms))
    rows = []
    for n, per, (*_, groups) in zip(sizes, best, cases, strict=True):
        print(f"  {n:8d} {groups:12d} {per * 1e3:14.3f} {per / best[0]:10.2f}")
        rows.append({"segments": n, "groups": groups, "ms_per_sweep": round(per * 1e3, 4),
                     "ratio_to_1000": round(per / best[0], 2)})
    ratio = rows[-1]["ratio_to_1000"]
    print(f"10,000 / 1,000 segments: {ratio:.2f}x (target <= 12x)")
    whole = whole_sampler(model)
    print(json.dumps({"max_wall_extent_m": MAX_WALL_EXTENT, "sizes": rows,
                      "ratio_10000_over_1000": ratio, "whole_sampler": whole},
                     separators=(",", ":")))


def whole_sampler(model: RomapModel) -> dict:
    """CPU seconds of the whole sampler on one hallway of 1,000 and of 10,000 segments."""
    maps = {n: synthetic_map(np.random.default_rng(n), n) for n in (1000, 10000)}
    best = dict.fromkeys(maps, float("inf"))
    for _ in range(3):
        for n, seg_map in maps.items():
            t0 = time.process_time()
            gibbs(model, seg_map, n_chains=2, n_sweeps=100, burn_in=20)
            best[n] = min(best[n], time.process_time() - t0)
    ratio = best[10000] / best[1000]
    print("whole sampler (gibbs, 2 chains x 100 sweeps), CPU s: "
          f"1,000 segments {best[1000]:.3f}, 10,000 segments {best[10000]:.3f}, {ratio:.2f}x")
    return {"cpu_s_1000": round(best[1000], 4), "cpu_s_10000": round(best[10000], 4),
            "ratio": round(ratio, 2)}


if __name__ == "__main__":
    main()
