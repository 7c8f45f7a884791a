"""Speed of learning and evaluation on the shared maps (not a test; prints a JSON last line).

    python benchmarks/bench_learning.py [--data DIR] [--jobs 2]

1. per feature set and learning method, seconds to train one fold (three environments) and to
   label the held-out one, serially (numba compiled beforehand);
2. wall-clock seconds of the whole evaluation of the three feature sets (``romap evaluate``'s
   cross-validation, without baselines) with ``--jobs`` workers, for ``pl`` and ``mcmc``.

Targets (issue 4): one fold trains in <= 5 s; the three feature sets evaluate in <= 2 min on 2
cores.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))

from romap.evaluation.cross_validation import cross_validate, load_environments  # noqa: E402
from romap.evaluation.methods import FEATURE_SETS, romap_factory  # noqa: E402
from romap.evaluation.summary import summarize  # noqa: E402


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", default=str(ROOT.parent / "shared/data/radish-segments"))
    parser.add_argument("--jobs", type=int, default=2)
    args = parser.parse_args()
    envs = load_environments(args.data)
    print(f"python {platform.python_version()} on {platform.machine()}, "
          f"{os.cpu_count()} cpus, {platform.platform()}")
    print(f"data: {args.data} ({sum(e.n_segments for e in envs)} segments)")
    start = time.perf_counter()
    cross_validate({"warm": romap_factory("all", "mcmc")}, envs[:2])  # numba compile / cache
    print(f"warm-up (numba compile or cache load): {time.perf_counter() - start:.1f} s")
    out: dict[str, float] = {}
    for method in ("pl", "mcmc"):
        for features in FEATURE_SETS:
            result = cross_validate({features: romap_factory(features, method)}, envs)
            fit = [f.fit_seconds for f in result.folds]
            pred = [f.predict_seconds for f in result.folds]
            pooled = summarize(result, features).pooled_accuracy
            print(f"{method:4s} {features:18s} fit/fold mean {sum(fit) / len(fit):5.2f} s, "
                  f"max {max(fit):5.2f} s; label/fold mean {sum(pred) / len(pred):5.2f} s; "
                  f"pooled {100 * pooled:.1f}%")
            out[f"fit_seconds_max_{method}_{features}"] = round(max(fit), 3)
        start = time.perf_counter()
        cross_validate({f: romap_factory(f, method) for f in FEATURE_SETS}, envs,
                       jobs=args.jobs)
        wall = time.perf_counter() - start
        print(f"{method:4s} whole evaluation, 3 feature sets, {args.jobs} jobs: {wall:.1f} s")
        out[f"evaluation_seconds_{method}_jobs{args.jobs}"] = round(wall, 2)
    print(json.dumps(out))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
