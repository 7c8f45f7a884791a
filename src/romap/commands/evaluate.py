"""``romap evaluate DIR``: leave-one-environment-out cross-validation, the paper's Tables 1-2.

Every ``.map`` file of DIR is an environment; each is labelled by models trained on the others.
RO-Map feature sets and per-segment baselines run on the same folds.
"""

from __future__ import annotations

import argparse
import json
import sys
import time

from romap.commands._common import add_jobs, add_plot, add_quiet, add_scale, add_seed, add_verb
from romap.errors import RomapError
from romap.evaluation.cross_validation import cross_validate, load_environments
from romap.evaluation.methods import (
    BASELINES,
    FEATURE_SETS,
    SELECTABLE_FEATURE_SETS,
    available_baselines,
    baseline_factory,
    learner_settings,
    romap_factory,
    shipped_sampler,
)
from romap.evaluation.output import check_output_path, write_result_text
from romap.evaluation.report import evaluation_json, format_table1, format_table2
from romap.evaluation.summary import summarize
from romap.limits import MAX_SEED


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = add_verb(subparsers, "evaluate",
                      "leave-one-environment-out evaluation (paper Tables 1 and 2)",
                      "Cross-validate over every .map file in DIR (one environment each): train "
                      "on the others, label the held-out one; RO-Map feature sets and baselines "
                      "on the same folds.")
    parser.add_argument("directory", metavar="DIR", help="folder of labelled .map files")
    parser.add_argument("--features", nargs="*", choices=SELECTABLE_FEATURE_SETS,
                        default=list(FEATURE_SETS),
                        help="RO-Map feature sets to evaluate (give none for baselines only)")
    parser.add_argument("--method", choices=("pl", "mcmc"), default="pl",
                        help="weight learning: pseudo-likelihood or MCMC maximum likelihood")
    parser.add_argument("--baselines", nargs="*", choices=BASELINES, default=list(BASELINES),
                        help="per-segment baselines (give none to skip them)")
    parser.add_argument("--nested-sigma", nargs="+", type=float, default=None, metavar="SIGMA",
                        help="choose the prior sigma per fold among these values by nested "
                        "leave-one-environment-out validation inside the training environments "
                        "(None: the fixed sigma of the learner)")
    parser.add_argument("--sampler", choices=("plain", "shipped"), default="plain",
                        help="how the held-out maps are labelled: the plain sampler (4 chains "
                        "x 1,000 sweeps) or the shipped model's (exact small units, sampling "
                        "to convergence, cluster moves; docs/sampler.md)")
    parser.add_argument("--seeds", type=int, default=1,
                        help="repetitions with different seeds (mean and spread reported)")
    parser.add_argument("--json", default=None, metavar="OUT", help="write the results as JSON")
    add_seed(parser)
    add_jobs(parser)
    parser.add_argument("--scheduler", default=None, metavar="local|ADDRESS",
                        help="Dask: 'local' starts a LocalCluster of --jobs workers, an address "
                        "(tcp://host:8786) uses a running cluster; None: a local process pool")
    add_plot(parser, "write confusion matrices and per-environment bars to FILE (.png/.svg)")
    add_scale(parser)
    add_quiet(parser)
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    for flag, value in (("--seeds", args.seeds), ("--jobs", args.jobs)):
        if value < 1:
            msg = f"{flag} must be at least 1, got {value}"
            raise RomapError(msg)
    if args.seed + args.seeds - 1 > MAX_SEED:
        msg = f"--seed + --seeds - 1 must be at most {MAX_SEED}, got {args.seed + args.seeds - 1}"
        raise RomapError(msg)
    if not args.features and not args.baselines:
        msg = "nothing to evaluate: give at least one feature set or baseline"
        raise RomapError(msg)
    if args.json:
        check_output_path(args.json)
    if args.plot:
        check_output_path(args.plot, (".png", ".svg", ".pdf"))
    environments = load_environments(args.directory, args.scale)
    baselines, skipped = available_baselines(tuple(args.baselines))
    for name in skipped:
        print(f"romap evaluate: note: baseline {name!r} skipped, scikit-learn is not installed "
              "(pip install 'romap[baselines]')", file=sys.stderr)
    if args.nested_sigma and not all(s > 0 for s in args.nested_sigma):
        msg = f"--nested-sigma values must be positive, got {args.nested_sigma}"
        raise RomapError(msg)
    if args.nested_sigma and len(args.nested_sigma) > 1 and len(environments) < 3:
        msg = (f"--nested-sigma needs at least 3 environments (one to test, two to validate "
               f"the choice on), {args.directory} has {len(environments)}")
        raise RomapError(msg)
    sampler = shipped_sampler() if args.sampler == "shipped" else None
    methods = {f: romap_factory(f, args.method, args.nested_sigma, sampler)
               for f in args.features}
    methods.update({b: baseline_factory(b) for b in baselines})
    start = time.perf_counter()
    result = cross_validate(methods, environments, n_repeats=args.seeds, base_seed=args.seed,
                            jobs=args.jobs, progress=not args.quiet,
                            scheduler=args.scheduler)
    wall = time.perf_counter() - start
    summaries = [summarize(result, m) for m in methods]
    romap_rows = summaries[:len(args.features)]
    print(format_table1(summaries, n_repeats=args.seeds))
    print()
    for summary in romap_rows or summaries:
        print(format_table2(summary, n_repeats=args.seeds, seed=args.seed))
        print()
    counts = ", ".join(f"{e.name}: {len(e.hallways)} hallways, {e.n_segments} segments"
                       for e in environments)
    for summary in romap_rows:
        if summary.chosen:
            picks = ", ".join(f"{e}: {'/'.join(c)}" for e, c in summary.chosen.items())
            print(f"nested choice [{summary.name}]: {picks}")
    print(f"environments: {counts}; method {args.method}; {args.seeds} seed(s) from "
          f"{args.seed}; {wall:.1f} s wall clock with {args.jobs} job(s)")
    if args.json:
        settings = {"directory": str(args.directory), "method": args.method,
                    "nested_sigma": args.nested_sigma,
                    "seeds": args.seeds, "seed": args.seed, "jobs": args.jobs,
                    "scale": args.scale, "wall_seconds": round(wall, 3),
                    "skipped_baselines": skipped,
                    "romap": {**learner_settings(args.method), **(sampler or {})},
                    "sampler": args.sampler}
        doc = evaluation_json(romap_rows, summaries[len(args.features):], settings)
        write_result_text(args.json, json.dumps(doc, indent=2) + "\n")
    if args.plot:
        from romap.evaluation.plot import plot_evaluation  # noqa: PLC0415 - matplotlib is slow

        plot_evaluation(summaries, args.plot)
    return 0
