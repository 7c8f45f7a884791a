"""Independent tasks on worker processes, results in task order: forked workers where that is
safe, joblib's loky workers elsewhere.

A loky (or ``spawn``) worker starts a fresh interpreter and imports romap, numpy, numba,
scipy.optimize and the fitted kernels again before its first task: most of a second each, which
ate the whole gain of ``romap evaluate --jobs 2`` on two cores. A forked worker starts as a copy
of the parent, with every module the parent imported (``preload``) and the task list already in
memory, so only a task's index crosses the pipe and only its result comes back.

Backends (``backend=`` or the ``ROMAP_POOL`` environment variable):

* ``fork`` (default on Linux and other POSIX systems except macOS): ``concurrent.futures``
  with the ``fork`` start method.
* ``loky`` (default on macOS and Windows): joblib's process pool. macOS can fork, but system
  libraries (Accelerate, Objective-C runtime) are not fork-safe, which is why Python's own
  default there is ``spawn``; Windows cannot fork.

``scheduler=`` sends the tasks to a Dask cluster instead: ``local`` starts a LocalCluster of
``jobs`` single-threaded workers, anything else is a running scheduler's address.

Results never depend on the backend or the number of jobs: every task carries its own seed.
"""

from __future__ import annotations

import multiprocessing
import os
import sys
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import ProcessPoolExecutor
from importlib import import_module
from typing import Any

#: The backends :func:`run_in_order` knows.
BACKENDS = ("fork", "loky")

#: The function and items of the running forked pool, inherited by its workers.
_WORK: tuple[Callable[[Any], Any], Sequence[Any]] | None = None


def default_backend() -> str:
    """``ROMAP_POOL`` when set, else ``fork`` where forking is safe (POSIX but macOS), else
    ``loky``."""
    chosen = os.environ.get("ROMAP_POOL", "").strip().lower()
    if chosen:
        if chosen not in BACKENDS:
            msg = f"ROMAP_POOL={chosen!r}: expected one of {', '.join(BACKENDS)}"
            raise ValueError(msg)
        return chosen
    forkable = "fork" in multiprocessing.get_all_start_methods()
    return "fork" if forkable and sys.platform != "darwin" else "loky"


def _run_item(index: int) -> Any:
    """Worker side of the forked pool: run the inherited function on the inherited item."""
    if _WORK is None:  # pragma: no cover - only if a worker was not forked from run_in_order
        msg = "romap.evaluation.pool: worker started without work"
        raise RuntimeError(msg)
    func, items = _WORK
    return func(items[index])


def _forked(func: Callable[[Any], Any], items: Sequence[Any], jobs: int) -> Iterator[Any]:
    global _WORK  # noqa: PLW0603 - handed to the forked workers, which copy this module
    if _WORK is not None:
        msg = "run_in_order is already running a forked pool in this process"
        raise RuntimeError(msg)
    _WORK = (func, items)
    try:
        context = multiprocessing.get_context("fork")
        with ProcessPoolExecutor(max_workers=jobs, mp_context=context) as pool:
            yield from pool.map(_run_item, range(len(items)))
    finally:
        _WORK = None


def _loky(func: Callable[[Any], Any], items: Sequence[Any], jobs: int) -> Iterator[Any]:
    from joblib import Parallel, delayed  # noqa: PLC0415 - only when this backend runs

    yield from Parallel(n_jobs=jobs, return_as="generator")(delayed(func)(x) for x in items)


def _dask(func: Callable[[Any], Any], items: Sequence[Any], jobs: int,
          address: str) -> Iterator[Any]:
    try:
        from dask.distributed import Client, LocalCluster  # noqa: PLC0415
    except ImportError:
        from romap.errors import RomapError  # noqa: PLC0415

        msg = ("--scheduler needs Dask's distributed scheduler, which is not installed "
               "(pip install 'romap[dask]')")
        raise RomapError(msg) from None
    cluster = (LocalCluster(n_workers=jobs, threads_per_worker=1, processes=True,
                            dashboard_address=None) if address == "local" else None)
    client = Client(cluster if cluster is not None else address)
    try:
        futures = client.map(func, list(items), pure=False)
        for future in futures:
            yield future.result()
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


def run_in_order(func: Callable[[Any], Any], items: Sequence[Any], jobs: int, *,
                 backend: str | None = None, preload: Sequence[str] = (),
                 scheduler: str | None = None) -> Iterator[Any]:
    """``func(item)`` for every item, yielded in the order of ``items`` as they finish.

    ``jobs`` worker processes (1: in this process, no pool). ``preload`` names modules the
    forked workers should start with (imported here first, once). ``func`` and the items must
    be picklable for the ``loky`` backend and Dask; ``fork`` needs neither. ``scheduler``:
    a Dask cluster (``local`` or an address) runs the tasks instead of a local pool.
    """
    if jobs < 1:
        msg = f"jobs must be at least 1, got {jobs}"
        raise ValueError(msg)
    if scheduler is not None:
        return _dask(func, items, jobs, scheduler)
    if jobs == 1 or len(items) <= 1:
        return (func(x) for x in items)
    kind = backend or default_backend()
    if kind not in BACKENDS:
        msg = f"unknown pool backend {kind!r}, expected one of {', '.join(BACKENDS)}"
        raise ValueError(msg)
    if kind == "loky":
        return _loky(func, items, jobs)
    for name in preload:
        import_module(name)
    return _forked(func, items, min(jobs, len(items)))
