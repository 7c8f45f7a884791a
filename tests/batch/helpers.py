"""Small simulated logs and worker functions for the batch tests (importable by workers)."""

from __future__ import annotations

import os
from pathlib import Path

from romap.batch.task import LogOutcome, MapTask
from romap.sim.generate import generate_world
from romap.sim.run import simulate_to_dir


def write_sim_log(folder: Path, seed: int) -> Path:
    """A short simulated office hallway as a CARMEN log; returns its path."""
    world = generate_world("office", seed=seed, hallway_length=(12, 12))
    return simulate_to_dir(world, folder, seed=seed, picture=None).log_path


def quick_ok(task: MapTask) -> LogOutcome:
    """Stand-in for mapping: succeeds at once (for scheduling tests)."""
    Path(task.out_dir).mkdir(parents=True, exist_ok=True)
    return LogOutcome(log=task.log, out_dir=task.out_dir, status="ok", segments=0)


def kill_for_kill_logs(task: MapTask) -> LogOutcome:
    """Kills its worker process for logs named ``kill*``; else :func:`quick_ok`."""
    if Path(task.log).name.startswith("kill"):
        os._exit(3)
    return quick_ok(task)


def kill_once(task: MapTask) -> LogOutcome:
    """Kills its worker the first time it sees a ``flaky*`` log (a marker file remembers)."""
    marker = Path(task.out_dir + ".attempted")
    if Path(task.log).name.startswith("flaky") and not marker.exists():
        marker.write_text("1")
        os._exit(3)
    return quick_ok(task)


def refuse(task: MapTask) -> LogOutcome:
    """Fails the test when called (for --resume)."""
    raise AssertionError(f"{task.log} was mapped again")
