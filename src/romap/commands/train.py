"""``romap train MAP_OR_DIR... --out MODEL.json``: fit an RO-Map on labelled maps.

Sub-models and pseudo-likelihood weights always; ``--method mcmc`` then refines the weights by
MCMC maximum likelihood (paper section 3.2). The model file is the Labeler's JSON document plus
a ``training`` record: data files, method, settings, romap version, and the command that
rebuilds it.
"""

from __future__ import annotations

import argparse
import shlex
import sys

import numpy as np

from romap.commands._common import add_out, add_scale, add_seed, add_verb
from romap.errors import RomapError
from romap.evaluation.methods import SELECTABLE_FEATURE_SETS
from romap.evaluation.output import check_output_path
from romap.labeler import Labeler
from romap.learning.data import load_training_maps
from romap.learning.model_file import save_trained
from romap.learning.pseudo_likelihood import DEFAULT_SIGMA
from romap.learning.training import DEFAULT_MCMC, METHODS, make_labeler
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
    parser.add_argument("--from-model", default=None, metavar="MODEL",
                        help="start from this fitted model file ('default': the shipped one); "
                        "needed when every map is only partially labelled")
    add_out(parser, "model file to write (JSON)")
    add_seed(parser)
    add_scale(parser)
    parser.add_argument("--quiet", "-q", action="store_true", help="no progress bar")
    parser.set_defaults(func=run)


def rebuild_command(args: argparse.Namespace) -> str:
    """The canonical command line that rebuilds the model from the same inputs."""
    parts = ["romap", "train", *args.inputs, "--features", args.features, "--method",
             args.method, "--sigma", repr(args.sigma), "--seed", str(args.seed), "--scale",
             repr(args.scale), "--out", args.out]
    if args.from_model is not None:
        parts[-2:-2] = ["--from-model", args.from_model]
    return " ".join(shlex.quote(p) for p in parts)


def starting_model(name: str | None) -> RomapModel | None:
    """The model of ``--from-model``: None, ``default`` (the shipped one) or a model file."""
    if name is None:
        return None
    if name == "default":
        from romap.learning.defaults import default_model  # noqa: PLC0415

        return default_model().model_
    return Labeler.load(name).model_


def run(args: argparse.Namespace) -> int:
    if not args.sigma > 0:
        msg = f"--sigma must be positive, got {args.sigma}"
        raise RomapError(msg)
    check_output_path(args.out)
    start = starting_model(args.from_model)
    maps, files = load_training_maps(args.inputs, args.scale, partial=True)
    learner = make_labeler(args.features, method=args.method, seed=args.seed, sigma=args.sigma)
    from tqdm import tqdm  # noqa: PLC0415 - only the CLI shows progress

    rounds = (learner.mcmc or DEFAULT_MCMC).max_rounds if args.method == "mcmc" else 0
    with tqdm(total=1 + rounds, desc="train", unit="step", file=sys.stderr,
              disable=args.quiet) as bar:
        bar.set_postfix_str("sub-models + pseudo-likelihood")

        def on_round(r: int, entry: dict[str, float]) -> None:
            bar.n = 1 + r
            bar.set_postfix(ess=f"{entry['ess']:.2f}", step=f"{entry['step']:.3f}")
            bar.refresh()

        learner.fit(maps, on_round=on_round, start=start)
        bar.n = bar.total
        bar.refresh()
    save_trained(learner, args.out, files=files, command=rebuild_command(args))
    n_segments = sum(len(m) for m in maps)
    n_known = sum(int(np.sum(m.true_labels >= 0)) for m in maps)
    known = "" if n_known == n_segments else f" ({n_known} with a true label)"
    print(f"trained '{args.features}' ({args.method}) on {len(files)} file(s), {len(maps)} "
          f"hallways, {n_segments} segments{known} -> {args.out}")
    return 0
