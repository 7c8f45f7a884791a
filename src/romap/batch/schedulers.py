"""Spreading the logs of a batch: a local process pool, or a Dask cluster (local or remote).

Both yield ``(index, record)`` as logs finish, in any order, and lose no log: a worker that dies
(killed, out of memory) makes its log run again; a log that kills its worker twice is reported
``failed``, never dropped.

The local pool is :mod:`concurrent.futures` (stdlib) rather than joblib: it tells which task a
dead worker took down with it. Workers are forked on Linux and spawned on macOS and Windows
(see :mod:`romap.evaluation.pool`).
"""

from __future__ import annotations

import multiprocessing
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed
from concurrent.futures.process import BrokenProcessPool
from typing import Any

from romap.errors import RomapError

Task = Callable[[Any], dict[str, Any]]
#: Message of a log whose worker died on every try.
WORKER_DIED = "the worker process died while mapping this log ({tries} tries)"


def _context() -> multiprocessing.context.BaseContext:
    from romap.evaluation.pool import default_backend  # noqa: PLC0415

    return multiprocessing.get_context("fork" if default_backend() == "fork" else "spawn")


def local_pool(task: Task, items: Sequence[Any], jobs: int,
               failed: Callable[[int, str], dict[str, Any]]) -> Iterator[tuple[int, dict]]:
    """``task(item)`` on ``jobs`` worker processes. When a worker dies the pool breaks and every
    unfinished log is run again, then one at a time in a pool of its own, so the log that kills
    its worker is found and reported with ``failed(index, message)``."""
    pending = list(range(len(items)))
    alone = False
    while pending:
        broken: list[int] = []
        groups = [[i] for i in pending] if alone else [pending]
        for group in groups:
            workers = 1 if alone else min(jobs, len(group))
            with ProcessPoolExecutor(max_workers=workers, mp_context=_context()) as pool:
                futures = {pool.submit(task, items[i]): i for i in group}
                for future in as_completed(futures):
                    index = futures[future]
                    try:
                        yield index, future.result()
                    except BrokenProcessPool:
                        broken.append(index)
        if alone:
            for index in broken:
                yield index, failed(index, WORKER_DIED.format(tries=2))
            return
        pending, alone = sorted(broken), True


def dask_cluster(task: Task, items: Sequence[Any], jobs: int, address: str,
                 failed: Callable[[int, str], dict[str, Any]]) -> Iterator[tuple[int, dict]]:
    """``task(item)`` on a Dask cluster: ``address`` ``local`` starts a LocalCluster of ``jobs``
    single-threaded worker processes, anything else is a running scheduler's address
    (``tcp://host:8786``). A task whose worker dies is retried by Dask (``retries=1``, then the
    scheduler's ``allowed-failures``) and reported failed when it keeps dying."""
    try:
        from dask.distributed import Client, LocalCluster  # noqa: PLC0415
        from dask.distributed import as_completed as dask_completed  # noqa: PLC0415
    except ImportError:
        msg = ("--scheduler needs Dask's distributed scheduler, which is not installed "
               "(pip install 'romap[dask]')")
        raise RomapError(msg) from None
    cluster = None
    try:
        if address == "local":
            cluster = LocalCluster(n_workers=jobs, threads_per_worker=1, processes=True,
                                   dashboard_address=None)
            client = Client(cluster)
        else:
            client = Client(address, timeout="20s")
    except OSError as err:
        msg = f"cannot reach the Dask scheduler at {address}: {err}"
        raise RomapError(msg) from None
    try:
        futures = client.map(task, list(items), pure=False, retries=1)
        index_of = {future.key: i for i, future in enumerate(futures)}
        for future in dask_completed(futures):
            index = index_of[future.key]
            try:
                yield index, future.result()
            except Exception as err:  # KilledWorker and the like
                yield index, failed(index, f"{type(err).__name__}: {err}")
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
