"""A batch on Dask: a ``LocalCluster`` started here, or a running cluster at an address.

Dask reschedules the task of a worker that dies on another worker (up to the scheduler's
``distributed.scheduler.allowed-failures``); a log that keeps killing workers ends as
``KilledWorker`` and is reported failed. Workers need romap installed and must see the logs
and the output folder at the same paths (a shared file system); paths are made absolute for a
remote cluster.
"""

from __future__ import annotations

import logging
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from typing import Any

from romap.batch.task import LogOutcome, MapTask
from romap.errors import RomapError

INSTALL_HINT = "pip install 'romap[dask]'"


def _distributed() -> Any:
    try:
        import distributed  # noqa: PLC0415
    except ImportError as err:
        msg = f"--scheduler needs Dask: {INSTALL_HINT} (import failed: {err})"
        raise RomapError(msg) from err
    return distributed


@contextmanager
def dask_client(scheduler: str, jobs: int) -> Iterator[Any]:
    """A connected ``distributed.Client``: ``"local"`` starts a LocalCluster of ``jobs``
    single-threaded worker processes, anything else is a scheduler address."""
    distributed = _distributed()
    if scheduler == "local":
        cluster = distributed.LocalCluster(n_workers=max(1, jobs), threads_per_worker=1,
                                           processes=True, dashboard_address=None,
                                           silence_logs=logging.ERROR)
        try:
            with distributed.Client(cluster) as client:
                yield client
        finally:
            cluster.close()
        return
    try:
        client = distributed.Client(scheduler, timeout="10s")
    except (OSError, TimeoutError, ValueError) as err:
        msg = f"cannot connect to the Dask scheduler at {scheduler!r}: {err}"
        raise RomapError(msg) from err
    with client:
        yield client


def run_dask(tasks: dict[int, MapTask], task_fn: Callable[[MapTask], LogOutcome],
             client: Any, on_done: Callable[[int, LogOutcome], None]) -> None:
    """Run every task on ``client``'s cluster, calling ``on_done`` as each finishes."""
    distributed = _distributed()
    indices = list(tasks)
    futures = client.map(task_fn, [tasks[i] for i in indices], pure=False)
    by_key = {f.key: i for f, i in zip(futures, indices, strict=True)}
    for future in distributed.as_completed(futures):
        index = by_key[future.key]
        task = tasks[index]
        try:
            outcome = future.result()
        except distributed.KilledWorker as err:
            outcome = LogOutcome(log=task.log, out_dir=task.out_dir, status="failed",
                                 error=f"{task.log}: Dask workers died while mapping this log "
                                 f"({type(err).__name__})")
        except Exception as err:
            outcome = LogOutcome(log=task.log, out_dir=task.out_dir, status="failed",
                                 error=f"{task.log}: {type(err).__name__}: {err}")
        on_done(index, outcome)
