"""``romap simulate --style NAME --seed N --out DIR``: a random hallway, its laser log and truth.

Writes ``world.json`` (the labelled geometry), ``scans.log.gz`` (a CARMEN log, readable by
``romap extract`` and ``romap map``), ``truth.npz`` (the surface each beam hit) and a picture of
the world with its trajectory and a few scans. ``--world FILE`` simulates a given world instead
of generating one (``--style`` and ``--length`` describe a generated world and are refused with
it, rather than silently ignored).
"""

from __future__ import annotations

import argparse

from romap.commands._common import add_force, add_out, add_plot, add_quiet, add_seed, add_verb, say

#: Style of the generated hallway when ``--style`` is not given.
DEFAULT_STYLE = "office"


def add_scanner_flags(parser: argparse.ArgumentParser) -> None:
    """Scanner and log-noise flags, with the defaults of :class:`romap.sim.laser.Scanner`."""
    from romap.sim.laser import Scanner  # noqa: PLC0415

    d = Scanner()
    g = parser.add_argument_group("scanner")
    g.add_argument("--beams", type=int, default=d.beams, help="beams per scan")
    g.add_argument("--fov", type=float, default=d.fov_deg, help="field of view, degrees")
    g.add_argument("--max-range", type=float, default=d.max_range, help="maximum range, metres")
    g.add_argument("--range-noise", type=float, default=d.range_sigma,
                   help="standard deviation of range noise, metres")
    g.add_argument("--dropout", type=float, default=d.dropout,
                   help="probability that a beam returns nothing")
    g.add_argument("--scan-spacing", type=float, default=d.scan_spacing,
                   help="metres travelled between scans")
    g.add_argument("--pose-noise", type=float, default=d.pose_sigma,
                   help="standard deviation of the residual pose error in x and y, metres")
    g.add_argument("--heading-noise", type=float, default=d.heading_sigma_deg,
                   help="standard deviation of the residual heading error, degrees")


def scanner_from_args(args: argparse.Namespace):
    """The :class:`~romap.sim.laser.Scanner` the flags describe."""
    from romap.sim.laser import Scanner  # noqa: PLC0415

    return Scanner(beams=args.beams, fov_deg=args.fov, max_range=args.max_range,
                   range_sigma=args.range_noise, dropout=args.dropout,
                   scan_spacing=args.scan_spacing, pose_sigma=args.pose_noise,
                   heading_sigma_deg=args.heading_noise)


def register(subparsers: argparse._SubParsersAction) -> None:
    from romap.sim.styles import STYLES  # noqa: PLC0415

    styles = "; ".join(f"{name}: {s.description}" for name, s in STYLES.items())
    parser = add_verb(subparsers, "simulate", "simulate a labelled hallway and its laser log",
                      description=f"Generate a random hallway of a building style, simulate a "
                      f"laser scanner driven along it and write world.json, scans.log.gz "
                      f"(CARMEN), truth.npz and a picture into --out. Styles: {styles}.")
    parser.add_argument("--style", default=None, choices=sorted(STYLES),
                        help=f"building style of the generated hallway; None means "
                        f"{DEFAULT_STYLE} (not with --world)")
    parser.add_argument("--world", default=None, metavar="FILE",
                        help="simulate this world JSON instead of generating one")
    parser.add_argument("--length", type=float, default=None,
                        help="hallway length in metres (5 to 500); None draws it from the style "
                        "(not with --world)")
    add_seed(parser)
    add_out(parser, "output folder (created if missing)")
    add_plot(parser, "picture of the world, trajectory and a few scans, relative to the "
             "working directory; None writes OUT/world.png")
    add_scanner_flags(parser)
    add_force(parser)
    add_quiet(parser)
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from romap.errors import InputError, RomapError  # noqa: PLC0415
    from romap.sim.generate import check_hallway_length, generate_world  # noqa: PLC0415
    from romap.sim.run import picture_path_of, simulate_to_dir  # noqa: PLC0415
    from romap.sim.world_io import read_world  # noqa: PLC0415

    scanner = scanner_from_args(args)  # bad flags fail before any reading or writing
    picture = True if args.plot is None else args.plot
    picture_path_of(args.out, picture)
    if args.world is not None:
        given = [flag for flag, value in (("--style", args.style), ("--length", args.length))
                 if value is not None]
        if given:
            msg = (f"{' and '.join(given)} describe{'s' * (len(given) == 1)} a generated "
                   f"hallway and cannot be used with --world (the world file fixes the geometry)")
            raise RomapError(msg)
        world = read_world(args.world)
    else:
        overrides = {}
        if args.length is not None:
            length = check_hallway_length(args.length, "--length")
            overrides["hallway_length"] = (length, length)
        world = generate_world(args.style or DEFAULT_STYLE, seed=args.seed, **overrides)
    from romap.io.output_set import OutputSet  # noqa: PLC0415

    with OutputSet(args.out, force=args.force) as outputs, OutputSet() as plot:
        where = picture if picture is True else plot.path(args.plot)
        try:
            files = simulate_to_dir(world, outputs.staging_folder(), scanner=scanner,
                                    seed=args.seed, picture=where)
        except InputError:
            raise
        except RomapError as err:  # about the world: name its file
            if args.world is None:
                raise
            raise InputError(args.world, str(err)) from None
        outputs.commit()
        plot.commit()
    files = plot.final_paths(outputs.final_paths(files, ("world_path", "log_path",
                                                          "truth_path", "picture_path")),
                             ("picture_path",))
    log = files.simulated.log
    say(args, f"world {world.name}: {len(world.walls)} walls, {len(world.doors)} doors "
          f"({sum(d.leaves == 2 for d in world.doors)} double, "
          f"{sum(d.is_open for d in world.doors)} open), {len(world.clutter)} clutter, "
          f"{len(files.simulated.surfaces)} surfaces")
    beams = int(log.widths.max()) if len(log) else 0
    say(args, f"{len(log)} scans x {beams} beams ({files.message}) along "
          f"{world.hallways[0].length:.1f} m" if world.hallways else f"{len(log)} scans")
    for path in (files.world_path, files.log_path, files.truth_path, files.picture_path):
        say(args, f"wrote {path}")
    return 0
