"""``romap demo [--out DIR]``: simulate a hallway, extract and label its map, print the accuracy.

The first thing to run after installing: it needs no data, exercises the whole road from laser
scans to labels (simulator -> CARMEN log -> reader -> line extraction and fusion -> hallways ->
labelling with the shipped default model) and compares the labels with the simulator's truth.
"""

from __future__ import annotations

import argparse
from dataclasses import replace

from romap.commands._common import add_force, add_out, add_quiet, add_seed, add_verb, say


def register(subparsers: argparse._SubParsersAction) -> None:
    from romap.sim.styles import STYLES  # noqa: PLC0415

    parser = add_verb(subparsers, "demo", "simulate a hallway, map and label it, print accuracy",
                      description="Simulate a hallway of a building style, write its CARMEN log, "
                      "extract the segment map from the log, label it with the default model and "
                      "print the extraction scores and the labelling accuracy against the "
                      "simulator's truth. Writes world.json, scans.log.gz, truth.npz, map.json "
                      "and demo.png into --out.")
    add_out(parser, "output folder (created if missing)", required=False)
    parser.set_defaults(out="romap-demo")
    add_seed(parser)
    parser.add_argument("--style", default="office", choices=sorted(STYLES),
                        help="building style of the simulated hallway")
    parser.add_argument("--length", type=float, default=30.0,
                        help="hallway length, metres (5 to 500)")
    parser.add_argument("--model", default=None, metavar="MODEL",
                        help="labelling model file; None uses the model shipped with romap")
    add_force(parser)
    add_quiet(parser)
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from romap.io.output_set import OutputSet  # noqa: PLC0415
    from romap.sim.demo import format_report, run_demo  # noqa: PLC0415
    from romap.sim.generate import check_hallway_length  # noqa: PLC0415

    length = check_hallway_length(args.length, "--length")
    with OutputSet(args.out, force=args.force) as outputs:
        result = run_demo(outputs.staging_folder(), style=args.style, seed=args.seed,
                          model=args.model, length=length)
        outputs.commit()
    files = outputs.final_paths(result.files, ("world_path", "log_path", "truth_path",
                                               "picture_path"))
    result = outputs.final_paths(replace(result, files=files), ("map_path", "picture_path"))
    for line in format_report(result):
        say(args, line)
    return 0
