"""``run_batch``: every log into its own folder of ``out_dir``, then the summary."""

from __future__ import annotations

import sys
from collections.abc import Callable, Sequence
from dataclasses import replace
from pathlib import Path
from typing import Any

from romap.batch.job import LogJob, completed, failure, map_one, output_names
from romap.batch.schedulers import dask_cluster, local_pool
from romap.batch.summary import write_summary


def run_batch(logs: Sequence[str | Path], out_dir: str | Path, *, scheduler: str | None = None,
              jobs: int = 1, template: LogJob | None = None, resume: bool = False,
              progress: bool = False,
              task: Callable[[LogJob], dict[str, Any]] = map_one) -> list[dict[str, Any]]:
    """Map every log as ``romap map`` does into ``out_dir/NAME/`` and write ``summary.json`` and
    ``summary.csv``; returns the records in the order of ``logs``.

    ``scheduler``: None for a local pool of ``jobs`` processes (``jobs`` 1: this process),
    ``"local"`` for a Dask LocalCluster of ``jobs`` workers, or a Dask scheduler's address.
    ``template`` carries the options every log shares (model, seed, pictures, reader options).
    ``resume`` skips logs whose folder holds the result of a successful earlier run.
    ``task`` maps one log (tests replace it).
    """
    from romap.pipeline import prepare_out_dir  # noqa: PLC0415

    out = prepare_out_dir(out_dir)
    paths = [str(log) for log in logs]
    names = output_names(paths)
    base = template or LogJob(log="", out_dir="")
    jobs_of = [replace(base, log=log, out_dir=str(out / name)) for log, name in zip(
        paths, names, strict=True)]
    records: list[dict[str, Any] | None] = [None] * len(paths)
    todo = []
    for i, job in enumerate(jobs_of):
        earlier = completed(job.out_dir) if resume else None
        if earlier is not None:
            records[i] = {**earlier, "resumed": True}
        else:
            todo.append(i)

    def failed(k: int, message: str) -> dict[str, Any]:
        return failure(paths[todo[k]], f"{paths[todo[k]]}: {message}")

    items = [jobs_of[i] for i in todo]
    if scheduler is not None:
        stream = dask_cluster(task, items, jobs, scheduler, failed)
    elif jobs > 1 and len(items) > 1:
        stream = local_pool(task, items, jobs, failed)
    else:
        stream = ((k, task(item)) for k, item in enumerate(items))
    from tqdm import tqdm  # noqa: PLC0415

    with tqdm(total=len(paths), initial=len(paths) - len(todo), desc="logs", unit="log",
              disable=not progress, file=sys.stderr) as bar:
        for k, record in stream:
            records[todo[k]] = record
            bar.update(1)
            bar.set_postfix(failed=sum(r is not None and r["status"] != "ok" for r in records))
    final = [{**record, "folder": name} for record, name in zip(records, names, strict=True)
             if record is not None]
    write_summary(out, final)
    return final
