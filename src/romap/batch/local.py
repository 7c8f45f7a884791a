"""The local process pool of a batch (joblib's loky executor), robust to a dying worker.

A worker that dies (killed, out of memory, a crash in compiled code) breaks the pool and every
log still running in it. Those logs are then run again one at a time, each in a fresh
single-worker pool, so that the log that kills its worker is the only one reported failed.
"""

from __future__ import annotations

from collections.abc import Callable
from concurrent.futures import Future, as_completed

from romap.batch.task import LogOutcome, MapTask

TaskFn = Callable[[MapTask], LogOutcome]
DoneFn = Callable[[int, LogOutcome], None]


def _died(task: MapTask, err: BaseException) -> LogOutcome:
    return LogOutcome(log=task.log, out_dir=task.out_dir, status="failed",
                      error=f"{task.log}: the worker process died while mapping this log "
                      f"({type(err).__name__})")


def run_local(tasks: dict[int, MapTask], task_fn: TaskFn, jobs: int, on_done: DoneFn) -> None:
    """Run every task, calling ``on_done(index, outcome)`` as each finishes (any order)."""
    if jobs <= 1:
        for index, task in tasks.items():
            on_done(index, task_fn(task))
        return
    from joblib.externals.loky import get_reusable_executor  # noqa: PLC0415

    executor = get_reusable_executor(max_workers=jobs, reuse=False)
    futures: dict[Future, int] = {executor.submit(task_fn, task): i for i, task in tasks.items()}
    broken: list[int] = []
    for future in as_completed(futures):
        index = futures[future]
        try:
            on_done(index, future.result())
        except Exception:
            broken.append(index)
    executor.shutdown(wait=True)
    for index in sorted(broken):
        single = get_reusable_executor(max_workers=1, reuse=False)
        try:
            outcome = single.submit(task_fn, tasks[index]).result()
        except Exception as err:
            outcome = _died(tasks[index], err)
        finally:
            single.shutdown(wait=True)
        on_done(index, outcome)
