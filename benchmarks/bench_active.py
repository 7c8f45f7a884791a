"""Label a few segments of a new building, retrain, score the rest (issue 12, item 4).

For every test building: a model trained without it (pseudo-likelihood, sigma 1.0 as the
shipped default) labels it with its true labels hidden; ``k`` of its segments get their true
label back, chosen by ``romap suggest``'s ranking (:func:`romap.active.rank_segments` of that
labelling; one batch, no retraining in between) or uniformly at random (``--seeds`` seeds); the
model is refitted on the training maps plus the partially labelled building
(:func:`romap.learning.partial.fit_partial`, starting from the model trained without it), and
scored on the building's *other* segments. Nothing here is tuned on a test building: sigma,
the ranking and the imputation are fixed beforehand.

Scenarios (``--scenario``):

* ``shared``: leave-one-environment-out over the four shared maps a, l, n, u;
* ``wide``: the same folds, the test map's true Doors stretched 1.8x about their midpoints
  (``benchmarks/stress_wide_doors.py``): a door type training never shows;
* ``university``: simulated ``university`` hallways (wide double doors in deep recesses, seeds
  0-3, 30 m, extracted by the pipeline; cached as in ``robust_sim_hallways.py``), trained on all
  four shared maps. Suggested segments the simulator left without a truth label are skipped
  (a simulated user cannot label them); random picks are drawn among segments with a truth.

Run (from the repository root), e.g.:
``PYTHONPATH=src python benchmarks/bench_active.py --scenario wide --envs u --budgets 10``
"""

from __future__ import annotations

import argparse
import sys
import time
from collections.abc import Iterator
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from robust_sim_hallways import extracted
from stress_wide_doors import stretch_doors

from romap.active import rank_segments
from romap.io import read_map
from romap.labeler import Labeler
from romap.learning.partial import fit_partial
from romap.pipeline import label_hallways
from romap.segment_map import NO_HALLWAY, SegmentMap

SHARED = Path(__file__).resolve().parents[1] / ".." / "shared" / "data" / "radish-segments"
SIGMA = 1.0


def buildings(scenario: str, envs: list[str], segments: Path, cache: Path
              ) -> Iterator[tuple[str, list[SegmentMap], SegmentMap]]:
    """(name, training maps, test building with its truth) for the scenario."""
    maps = {p.stem: read_map(p) for p in sorted(segments.glob("*.map"))}
    if scenario == "university":
        cache.mkdir(parents=True, exist_ok=True)
        for seed in (int(e) for e in envs):
            sim = extracted("university", seed, cache)
            yield f"university{seed}", list(maps.values()), sim.subset(sim.hallways != NO_HALLWAY)
        return
    for env in envs:
        train = [m for e, m in maps.items() if e != env]
        test = maps[env] if scenario == "shared" else stretch_doors(maps[env], 1.8)
        yield env, train, test


def accuracy(labels: np.ndarray, truth: np.ndarray, scored: np.ndarray) -> tuple[int, int]:
    ok = scored & (truth >= 0) & (labels >= 0)
    return int(np.sum(labels[ok] == truth[ok])), int(ok.sum())


def run_building(name: str, train: list[SegmentMap], test: SegmentMap, *, budgets: list[int],
                 seeds: int, rounds: int) -> list[tuple[str, int, int, int, int]]:
    """Rows (strategy, k, seed, right, total) for one building."""
    base = Labeler(sigma=SIGMA).fit(train)
    hidden = test.copy()
    hidden.true_labels[:] = -1
    predicted = label_hallways(hidden, base)
    everything = np.ones(len(test), dtype=bool)
    rows = [("none", 0, 0, *accuracy(predicted.labels, test.true_labels, everything))]
    ranking = [i for i in rank_segments(predicted) if test.true_labels[i] >= 0]
    labelable = np.flatnonzero(test.true_labels >= 0)
    for k in budgets:
        picks = [("suggest", 0, np.asarray(ranking[:k]))]
        picks += [("random", s, np.random.default_rng(s).choice(labelable, k, replace=False))
                  for s in range(seeds)]
        for strategy, seed, chosen in picks:
            known = np.zeros(len(test), dtype=bool)
            known[chosen] = True
            part = test.copy()
            part.true_labels[~known] = -1
            model = fit_partial("all", [*train, part], sigma=SIGMA, start=base.model_,
                                rounds=rounds, seed=seed)
            out = label_hallways(test, Labeler.from_model(model, sigma=SIGMA))
            rows.append((strategy, k, seed, *accuracy(out.labels, test.true_labels, ~known)))
        print(f"  {name} k={k} done", file=sys.stderr, flush=True)
    return rows


def summarize(path: Path) -> None:
    """Pooled accuracy per scenario, strategy and k from rows this script printed (random:
    mean, min and max over seeds of the accuracy pooled over buildings)."""
    right: dict[tuple[str, str, int, int], int] = {}
    total: dict[tuple[str, str, int, int], int] = {}
    names: dict[str, set[str]] = {}
    for line in path.read_text().splitlines():
        if not line or line.startswith("#"):
            continue
        scenario, name, strategy, k, seed, r, t, _ = line.split("\t")
        key = (scenario, strategy, int(k), int(seed))
        right[key] = right.get(key, 0) + int(r)
        total[key] = total.get(key, 0) + int(t)
        names.setdefault(scenario, set()).add(name)
    print("| scenario (buildings) | labels | suggested | random (mean, min-max over seeds) |")
    print("| --- | --- | --- | --- |")
    for scenario in sorted(names):
        ks = sorted({k for (s, _, k, _) in right if s == scenario})
        for k in ks:
            acc = {key: 100.0 * right[key] / total[key] for key in right
                   if key[0] == scenario and key[2] == k}
            sug = [v for key, v in acc.items() if key[1] in ("suggest", "none")]
            ran = [v for key, v in acc.items() if key[1] == "random"]
            shown = f"{sug[0]:.1f}%" if sug else "-"
            rand = (f"{np.mean(ran):.1f}% ({min(ran):.1f}-{max(ran):.1f}, {len(ran)} seeds)"
                    if ran else "-")
            print(f"| {scenario} ({', '.join(sorted(names[scenario]))}) | {k} | {shown} | "
                  f"{rand} |")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--scenario", choices=("shared", "wide", "university"), default="wide")
    ap.add_argument("--envs", nargs="+", default=None,
                    help="test environments (a l n u), or simulation seeds for university")
    ap.add_argument("--budgets", nargs="+", type=int, default=[5, 10, 20])
    ap.add_argument("--seeds", type=int, default=3, help="random-choice seeds per budget")
    ap.add_argument("--rounds", type=int, default=2, help="imputation / refit rounds")
    ap.add_argument("--segments", type=Path, default=SHARED)
    ap.add_argument("--cache", type=Path, default=Path("/tmp/romap-robust"))
    ap.add_argument("--summarize", type=Path, default=None, metavar="ROWS.tsv",
                    help="only print the table of rows saved from earlier runs")
    args = ap.parse_args()
    if args.summarize is not None:
        summarize(args.summarize)
        return
    envs = args.envs or (["0", "1", "2", "3"] if args.scenario == "university"
                         else ["a", "l", "n", "u"])
    start = time.perf_counter()
    for name, train, test in buildings(args.scenario, envs, args.segments, args.cache):
        for strategy, k, seed, right, total in run_building(name, train, test,
                                                            budgets=args.budgets, seeds=args.seeds,
                                                            rounds=args.rounds):
            print(f"{args.scenario}\t{name}\t{strategy}\t{k}\t{seed}\t{right}\t{total}\t"
                  f"{100.0 * right / max(total, 1):.1f}%", flush=True)
    print(f"# {time.perf_counter() - start:.0f} s", file=sys.stderr)


if __name__ == "__main__":
    main()
