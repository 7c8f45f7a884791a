"""One simulation written to a folder: what ``romap simulate`` and ``romap demo`` produce.

Files in the folder:

* ``world.json``: the true world (:mod:`romap.sim.world_io`);
* ``scans.log.gz``: the CARMEN log (:mod:`romap.sim.carmen_writer`);
* ``truth.npz``: per beam the index of the surface hit (``hits`` (S, B), -1 none), the true
  scan poses (``true_poses`` (S, 3)) and the surface ids (``surface_ids`` (M,)), in the order of
  ``World.surfaces()``;
* ``world.png``: the world with its trajectory and a few scans (or a picture elsewhere).
"""

from __future__ import annotations

import io
from dataclasses import dataclass, fields
from pathlib import Path

import numpy as np

from romap.errors import InputError
from romap.io.atomic import atomic_write_bytes
from romap.sim.carmen_writer import write_carmen
from romap.sim.laser import Scanner, SimulatedLog, simulate_scans
from romap.sim.world import World
from romap.sim.world_io import write_world


@dataclass
class SimulationFiles:
    """Where :func:`simulate_to_dir` wrote its results, and the simulation itself."""

    world_path: Path
    log_path: Path
    truth_path: Path
    picture_path: Path | None
    simulated: SimulatedLog
    message: str


def scanner_header(world: World, scanner: Scanner, seed: int) -> str:
    """Comment lines for the log: what was simulated, so the log documents itself."""
    params = " ".join(f"{f.name}={getattr(scanner, f.name)}" for f in fields(scanner))
    return (f"simulated by romap: world {world.name} (style {world.style}, seed {world.seed}), "
            f"scan seed {seed}\nscanner {params}")


def write_truth(sim: SimulatedLog, path: str | Path) -> None:
    """The beam truth as a compressed ``.npz`` (written atomically)."""
    buf = io.BytesIO()
    np.savez_compressed(buf, hits=sim.hits.astype(np.int32), true_poses=sim.true_poses,
                        surface_ids=np.array(sim.surfaces.ids))
    atomic_write_bytes(path, buf.getvalue())


def picture_path_of(out_dir: str | Path, picture: str | Path | bool | None) -> Path | None:
    """Where the picture goes: ``OUT/world.png`` for True, None for False/None, otherwise the
    path itself (relative to the working directory, like every ``--plot``). Checks the
    extension and that the path is no folder, so a bad picture fails before any work."""
    if picture is None or picture is False:
        return None
    from romap.plot.save import picture_format  # noqa: PLC0415  (matplotlib only when drawing)

    path = Path(out_dir) / "world.png" if picture is True else Path(picture)
    picture_format(path)
    if path.is_dir():
        raise InputError(path, "is a folder, expected a picture file name")
    return path


def simulate_to_dir(world: World, out_dir: str | Path, *, scanner: Scanner | None = None,
                    seed: int = 0, picture: str | Path | bool | None = True,
                    n_scans_drawn: int = 4) -> SimulationFiles:
    """Simulate scans of ``world`` and write world, log, truth and a picture into ``out_dir``.

    ``picture``: True draws ``out_dir/world.png``; a path draws there (relative to the working
    directory, not to ``out_dir``); False or None draws nothing. A bad picture path and an
    output folder that cannot be made raise :class:`InputError` before anything is written.
    ``seed`` seeds the scan noise.
    """
    picture_path = picture_path_of(out_dir, picture)
    out = Path(out_dir)
    if out.exists() and not out.is_dir():
        raise InputError(out, "is a file, expected an output folder")
    sc = scanner or Scanner()
    sim = simulate_scans(world, sc, seed=seed)  # raises on a world it cannot scan: no files yet
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as err:
        raise InputError(out, f"cannot create the output folder: {err.strerror or err}") from err
    world_path, log_path, truth_path = out / "world.json", out / "scans.log.gz", out / "truth.npz"
    write_world(world, world_path)
    message = write_carmen(sim.log, log_path, header=scanner_header(world, sc, seed))
    write_truth(sim, truth_path)
    if picture_path is not None:
        from romap.sim.plot import plot_world  # noqa: PLC0415  (matplotlib only when drawing)

        plot_world(world, picture_path, sim.log, n_scans=n_scans_drawn)
    return SimulationFiles(world_path, log_path, truth_path, picture_path, sim, message)
