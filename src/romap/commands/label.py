"""``romap label MAP [--model MODEL] --out OUT.json``: label a map's segments with a fitted model.

Without ``--model`` the default model shipped with romap is used (see
:mod:`romap.learning.defaults`).
"""

from __future__ import annotations

import argparse
import os
from pathlib import Path

import numpy as np

from romap.commands._common import (
    add_out,
    add_plot,
    add_quiet,
    add_scale,
    add_seed,
    add_verb,
    check_sampler_flags,
    note,
    say,
)
from romap.errors import InputError, RomapError
from romap.evaluation.output import check_output_path
from romap.inference.convergence import convergence_notes
from romap.inference.gibbs import DECISIONS
from romap.io.formats import read_map, write_map
from romap.io.output_set import OutputSet
from romap.labeler import Labeler
from romap.labelling import label_hallways
from romap.learning.defaults import default_model, default_model_info
from romap.learning.model_file import read_training_record
from romap.limits import MAX_EXACT_STATES
from romap.plot import picture_format, plot_map
from romap.segment_map import NO_HALLWAY


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = add_verb(subparsers, "label", "label the segments of a map as Wall/Door/Other",
                      "Label every segment of MAP with a fitted RO-Map model (Gibbs sampling) "
                      "and write labels and marginals as a romap JSON map.")
    parser.add_argument("map", metavar="MAP", help="segment map (.map paper format, or any "
                        "format romap.io reads)")
    parser.add_argument("--model", "-m", default=None,
                        help="fitted model file written by 'romap train' or Labeler.save (JSON); "
                        "None: the default model shipped with romap")
    add_out(parser, "output romap JSON map with labels and marginals")
    add_plot(parser)
    add_seed(parser)
    add_scale(parser)
    parser.add_argument("--chains", type=int, default=None,
                        help="Gibbs chains per hallway; None: the model's setting")
    parser.add_argument("--sweeps", type=int, default=None,
                        help="sweeps per chain including burn-in; None: the model's")
    parser.add_argument("--burn-in", type=int, default=None,
                        help="sweeps discarded per chain; None: the model's")
    parser.add_argument("--block-every", type=int, default=None, metavar="SWEEPS",
                        help="sweeps between block-move passes (0: none); None: the model's")
    parser.add_argument("--anneal", type=int, default=None, metavar="SWEEPS",
                        help="burn-in sweeps at rising inverse temperature; None: the model's")
    parser.add_argument("--temps", type=int, default=None,
                        help="parallel-tempering replicas per chain (1: none); None: the "
                        "model's")
    parser.add_argument("--decision", choices=DECISIONS, default=None,
                        help="final labels: most frequent (counts) or the best kept state; "
                        "None: the model's")
    parser.add_argument("--exact-states", type=int, default=None, metavar="N",
                        help="label units of at most N labellings (3^segments) exactly, by "
                        "enumeration (0: never); None: the model's")
    parser.add_argument("--max-mcse", type=float, default=None, metavar="E",
                        help="sample other units until every marginal's Monte Carlo error is "
                        "at most E and R-hat passes (0: fixed sweeps); None: the model's")
    parser.add_argument("--max-sweeps", type=int, default=None, metavar="SWEEPS",
                        help="cap of sweeps per chain of --max-mcse; None: the model's")
    add_quiet(parser)
    parser.set_defaults(func=run)


def check_trust_flags(labeler: Labeler) -> None:
    """Refuse out-of-range ``--exact-states``, ``--max-mcse``, ``--max-sweeps`` in one line."""
    if not 0 <= labeler.exact_states <= MAX_EXACT_STATES or not 0 <= labeler.max_mcse <= 0.5:
        msg = (f"need --exact-states in [0, {MAX_EXACT_STATES}] and --max-mcse in [0, 0.5], got "
               f"{labeler.exact_states} and {labeler.max_mcse}")
        raise RomapError(msg)
    if labeler.max_mcse > 0 and labeler.max_sweeps < labeler.n_sweeps:
        msg = (f"--max-sweeps ({labeler.max_sweeps}) must be at least the sweeps per chain "
               f"({labeler.n_sweeps})")
        raise RomapError(msg)


def training_note(map_path: str, model: str | None) -> str:
    """`` (this map was in the model's training data)`` when the model's training record lists
    a file of the same name as ``map_path``, so accuracy on it is not read as generalisation."""
    record = read_training_record(model) if model is not None else default_model_info()
    files = record.get("files", [])
    if isinstance(files, list) and Path(map_path).name in files:
        return " (this map was in the model's training data)"
    return ""


def run(args: argparse.Namespace) -> int:
    if args.out.endswith(("/", os.sep)) or Path(args.out).is_dir():
        raise InputError(args.out, "--out must be a .json file, not a folder")
    if Path(args.out).suffix.lower() != ".json":
        raise InputError(args.out, "--out must be a .json file (a romap map document)")
    if args.plot is not None:
        picture_format(args.plot)
    for path in (args.out, args.plot):
        if path is not None:
            check_output_path(path)  # writable (or creatable) before the sampler runs
    labeler = Labeler.load(args.model) if args.model is not None else default_model()
    labeler.seed = args.seed
    for name, value in (("n_chains", args.chains), ("n_sweeps", args.sweeps),
                        ("burn_in", args.burn_in), ("block_every", args.block_every),
                        ("anneal", args.anneal), ("n_temps", args.temps),
                        ("decision", args.decision), ("exact_states", args.exact_states),
                        ("max_mcse", args.max_mcse), ("max_sweeps", args.max_sweeps)):
        if value is not None:
            setattr(labeler, name, value)
    check_sampler_flags(labeler.n_chains, labeler.n_sweeps, labeler.burn_in)
    check_trust_flags(labeler)
    if labeler.backend == "numpy":
        note(args, "label", "the model asks for the numpy sampler (backend \"numpy\"), which is "
             "much slower than the numba kernel")
    seg_map = read_map(args.map, scale=args.scale)
    outside = int(np.sum(seg_map.hallways == NO_HALLWAY))
    with convergence_notes("label"):
        # As ``romap map``: the model describes hallways; segments in none stay unlabelled.
        labelled = label_hallways(seg_map, labeler) if outside else labeler.predict(seg_map)
    if outside:
        note(args, "label", f"{outside} segments of {args.map} belong to no hallway and stay "
             "unlabelled")
    with OutputSet() as outputs:  # the map and its picture are replaced together
        write_map(labelled, outputs.path(args.out))
        pages = [] if args.plot is None else plot_map(labelled, outputs.path(args.plot))
        outputs.commit()
    if len(pages) > 1:
        say(args, f"pictures: {', '.join(str(outputs.target_of(p)) for p in pages)}")
    n = len(labelled) - outside
    if labelled.has_truth and n:
        inside = labelled.hallways != NO_HALLWAY
        acc = float((labelled.labels[inside] == labelled.true_labels[inside]).mean())
        say(args, f"labelled {n} segments of {args.map}: accuracy {acc:.1%} against the true "
            f"labels{training_note(args.map, args.model)}")
    else:
        say(args, f"labelled {n} segments of {args.map}")
    return 0
