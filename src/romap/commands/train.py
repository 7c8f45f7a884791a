"""``romap train MAP_OR_DIR... --out MODEL.json``: fit an RO-Map on labelled maps.

Sub-models and pseudo-likelihood weights always; ``--method mcmc`` then refines the weights by
MCMC maximum likelihood (paper section 3.2). ``--sim N`` adds randomised simulated hallways
(:mod:`romap.learning.sim_data`), a ``--sim-weight`` share of the real data or one chosen by
``--nested-sim-weight`` (:mod:`romap.learning.sim_mixing`). The model file is the Labeler's JSON
document plus a ``training`` record: data files, simulated data, method, settings, romap
version, and the command that rebuilds it.
"""

from __future__ import annotations

import argparse
import shlex
import sys

import numpy as np

from romap.commands._common import add_out, add_quiet, add_scale, add_seed, add_verb
from romap.errors import RomapError
from romap.evaluation.methods import SELECTABLE_FEATURE_SETS
from romap.evaluation.output import check_output_path
from romap.labeler import Labeler
from romap.learning.data import load_training_maps
from romap.learning.model_file import save_trained
from romap.learning.pseudo_likelihood import DEFAULT_SIGMA
from romap.learning.sim_data import DEFAULT_SIM_CACHE, SIM_DATA_VERSION, SIM_LENGTH
from romap.learning.sim_mixing import SIM_WEIGHT_CANDIDATES, SimMixedLearner
from romap.learning.training import DEFAULT_MCMC, METHODS, RomapLearner, make_labeler
from romap.model import RomapModel


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = add_verb(subparsers, "train", "fit an RO-Map model on labelled maps",
                      "Fit the generative sub-models and the weights of an RO-Map on labelled "
                      "maps (files or folders of .map files) and save the model as JSON.")
    parser.add_argument("inputs", nargs="+", metavar="MAP_OR_DIR",
                        help="labelled map files, or folders whose map files are all used")
    parser.add_argument("--features", choices=SELECTABLE_FEATURE_SETS, default="all",
                        help="feature set (paper Table 1 columns)")
    parser.add_argument("--method", choices=METHODS, default="pl",
                        help="pl: maximum pseudo-likelihood; mcmc: then MCMC maximum likelihood")
    parser.add_argument("--sigma", type=float, default=DEFAULT_SIGMA,
                        help="standard deviation of the Gaussian prior on every weight")
    sim = parser.add_argument_group("simulated training data")
    sim.add_argument("--sim", type=int, default=0, metavar="N",
                     help="randomised simulated worlds to generate (cached) and mix in")
    sim.add_argument("--sim-seed", type=int, default=0,
                     help="seed of the first simulated world (worlds SEED .. SEED+N-1)")
    sim.add_argument("--sim-cache", default=str(DEFAULT_SIM_CACHE), metavar="DIR",
                     help="folder caching the simulated maps (results do not depend on it)")
    share = sim.add_mutually_exclusive_group()
    share.add_argument("--sim-weight", type=float, default=None, metavar="W",
                       help="simulated segments = W times the real ones (default: nested)")
    share.add_argument("--nested-sim-weight", default=None, metavar="W1,W2,...",
                       help="choose the weight among these by leave-one-environment-out "
                       "validation on the real training maps (default "
                       f"{','.join(f'{w:g}' for w in SIM_WEIGHT_CANDIDATES)})")
    sampler = parser.add_argument_group("sampler settings stored in the model")
    sampler.add_argument("--chains", type=int, default=4, help="Gibbs chains per hallway")
    sampler.add_argument("--block-every", type=int, default=0, metavar="SWEEPS",
                         help="sweeps between block-move passes (0: none)")
    sampler.add_argument("--anneal", type=int, default=0, metavar="SWEEPS",
                         help="burn-in sweeps run at rising inverse temperature (0: none)")
    parser.add_argument("--from-model", default=None, metavar="MODEL",
                        help="start from this fitted model file ('default': the shipped one); "
                        "needed when every map is only partially labelled")
    add_out(parser, "model file to write (JSON)")
    add_seed(parser)
    add_scale(parser)
    add_quiet(parser)
    parser.set_defaults(func=run)


def rebuild_command(args: argparse.Namespace) -> str:
    """The canonical command line that rebuilds the model from the same inputs."""
    parts = ["romap", "train", *args.inputs, "--features", args.features, "--method",
             args.method, "--sigma", repr(args.sigma), "--seed", str(args.seed), "--scale",
             repr(args.scale)]
    if args.sim:
        parts += ["--sim", str(args.sim), "--sim-seed", str(args.sim_seed)]
        parts += (["--sim-weight", repr(args.sim_weight)] if args.sim_weight is not None
                  else ["--nested-sim-weight", ",".join(f"{w:g}" for w in sim_candidates(args))])
    if args.from_model is not None:
        parts += ["--from-model", args.from_model]
    parts += ["--chains", str(args.chains), "--block-every", str(args.block_every), "--anneal",
              str(args.anneal), "--out", args.out]
    return " ".join(shlex.quote(p) for p in parts)


def starting_model(name: str | None) -> RomapModel | None:
    """The model of ``--from-model``: None, ``default`` (the shipped one) or a model file."""
    if name is None:
        return None
    if name == "default":
        from romap.learning.defaults import default_model  # noqa: PLC0415

        return default_model().model_
    return Labeler.load(name).model_


def sim_candidates(args: argparse.Namespace) -> tuple[float, ...]:
    """The candidate sim weights of ``--nested-sim-weight`` (one-line error when malformed)."""
    if args.nested_sim_weight is None:
        return SIM_WEIGHT_CANDIDATES
    try:
        weights = tuple(float(w) for w in args.nested_sim_weight.split(","))
    except ValueError:
        weights = ()
    if not weights or not all(w >= 0 for w in weights):
        msg = (f"--nested-sim-weight must be comma-separated numbers >= 0, got "
               f"{args.nested_sim_weight!r}")
        raise RomapError(msg)
    return weights


def make_learner(args: argparse.Namespace) -> RomapLearner:
    """The learner the flags describe, simulated maps generated (or read from the cache)."""
    sampler = {"n_chains": args.chains, "block_every": args.block_every, "anneal": args.anneal}
    for flag, value in (("--chains", args.chains - 1), ("--block-every", args.block_every),
                        ("--anneal", args.anneal), ("--sim", args.sim)):
        if value < 0:
            msg = f"{flag} must be >= {1 if flag == '--chains' else 0}, got {value}"
            raise RomapError(msg)
    if not args.sim and (args.sim_weight is not None or args.nested_sim_weight is not None):
        msg = "--sim-weight and --nested-sim-weight need simulated worlds: add --sim N"
        raise RomapError(msg)
    if not args.sim:
        return make_labeler(args.features, method=args.method, seed=args.seed, sigma=args.sigma,
                            **sampler)
    if args.sim_weight is not None and not args.sim_weight >= 0:
        msg = f"--sim-weight must be >= 0, got {args.sim_weight}"
        raise RomapError(msg)
    from romap.learning.sim_data import simulated_training_maps  # noqa: PLC0415

    sim_maps = simulated_training_maps(args.sim, seed=args.sim_seed, cache_dir=args.sim_cache,
                                       progress=not args.quiet)
    nested = None if args.sim_weight is not None else sim_candidates(args)
    return SimMixedLearner(sim_maps, args.sim_weight or 0.0, nested=nested,
                           features=args.features, method=args.method, seed=args.seed,
                           sigma=args.sigma, **sampler)


def simulated_record(learner: RomapLearner, args: argparse.Namespace) -> dict | None:
    """The model file's ``training.simulated`` entry (None without simulated data)."""
    if not isinstance(learner, SimMixedLearner):
        return None
    used = learner.sim_used_
    return {"worlds": args.sim, "first_seed": args.sim_seed, "generator": "random",
            "data_version": SIM_DATA_VERSION, "hallway_length": SIM_LENGTH,
            "weight": learner.weight,
            "weight_chosen_by": "given" if learner.nested is None else "nested LOEO",
            "nested_scores": {f"{w:g}": s for w, s in learner.nested_scores_.items()},
            "hallways_used": len(used), "segments_used": sum(len(m) for m in used),
            "real_segments": learner.n_real_segments_}


def run(args: argparse.Namespace) -> int:
    if not args.sigma > 0:
        msg = f"--sigma must be positive, got {args.sigma}"
        raise RomapError(msg)
    check_output_path(args.out)
    start = starting_model(args.from_model)
    if start is not None and args.sim:
        raise RomapError("--from-model with --sim is not supported: train on the simulated "
                         "worlds without --from-model, or label them as partial maps")
    maps, files = load_training_maps(args.inputs, args.scale, partial=True)
    learner = make_learner(args)
    from tqdm import tqdm  # noqa: PLC0415 - only the CLI shows progress

    rounds = (learner.mcmc or DEFAULT_MCMC).max_rounds if args.method == "mcmc" else 0
    with tqdm(total=1 + rounds, desc="train", unit="step", file=sys.stderr,
              disable=args.quiet) as bar:
        bar.set_postfix_str("sub-models + pseudo-likelihood")

        def on_round(r: int, entry: dict[str, float]) -> None:
            bar.n = 1 + r
            bar.set_postfix(ess=f"{entry['ess']:.2f}", step=f"{entry['step']:.3f}")
            bar.refresh()

        if start is None:
            learner.fit(maps, on_round=on_round)
        else:
            learner.fit(maps, on_round=on_round, start=start)
        bar.n = bar.total
        bar.refresh()
    simulated = simulated_record(learner, args)
    save_trained(learner, args.out, files=files, command=rebuild_command(args),
                 simulated=simulated)
    n_segments = sum(len(m) for m in maps)
    n_known = sum(int(np.sum(m.true_labels >= 0)) for m in maps)
    known = "" if n_known == n_segments else f" ({n_known} with a true label)"
    extra = ""
    if simulated is not None:
        extra = (f" + {simulated['hallways_used']} simulated hallways, "
                 f"{simulated['segments_used']} segments (sim weight {simulated['weight']:g}, "
                 f"{simulated['weight_chosen_by']})")
    print(f"trained '{args.features}' ({args.method}) on {len(files)} file(s), {len(maps)} "
          f"hallways, {n_segments} segments{known}{extra} -> {args.out}")
    return 0
