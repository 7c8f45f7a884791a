"""``run_batch``: map many logs into one folder, locally or on Dask, with one summary."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from romap.batch.local import run_local
from romap.batch.names import folder_names
from romap.batch.summary import write_summary
from romap.batch.task import LogOutcome, MapTask, completed_outcome, map_one
from romap.errors import RomapError


@dataclass
class BatchResult:
    """The outcome of every log, in the order given, and where the summary went."""

    outcomes: list[LogOutcome]
    summary_path: Path

    @property
    def failed(self) -> int:
        """How many logs failed."""
        return sum(o.status != "ok" for o in self.outcomes)


def _progress(total: int, enabled: bool) -> Any:
    from tqdm import tqdm  # noqa: PLC0415

    return tqdm(total=total, unit="log", desc="romap batch", disable=not enabled, leave=False)


def run_batch(logs: Sequence[str], out_dir: str | Path, *, model: str | None = None,
              seed: int = 0, image_format: str = "png",
              log_options: dict[str, Any] | None = None, scheduler: str | None = None,
              jobs: int = 1, resume: bool = False, progress: bool = False,
              align: bool = False,
              task_fn: Callable[[MapTask], LogOutcome] = map_one) -> BatchResult:
    """Map every log into ``out_dir/NAME/`` exactly as ``romap map`` does.

    ``scheduler`` None runs a local joblib pool of ``jobs`` processes (in this process for
    ``jobs == 1``); ``"local"`` starts a Dask LocalCluster of ``jobs`` workers; any other value
    is the address of a running Dask scheduler. ``resume`` skips logs whose folder already
    holds a complete map of the same file. ``align`` aligns each log's scans first (as
    ``romap map --align``; needs ``romap[slam]``). One bad log never stops the others; each outcome,
    failed or not, is in ``summary.json`` / ``summary.csv``.
    """
    from romap import pipeline  # noqa: PLC0415

    if not logs:
        raise RomapError("no logs given (name them, or use --list FILE)")
    if jobs < 1:
        raise RomapError(f"--jobs must be at least 1, got {jobs}")
    out = pipeline.prepare_out_dir(out_dir)
    pipeline.resolve_labeler(model)  # a bad model file fails here, once, before any work
    remote = scheduler not in (None, "local")
    names = folder_names(list(logs))
    tasks = {}
    for i, (log, name) in enumerate(zip(logs, names, strict=True)):
        log_path = str(Path(log).resolve()) if remote else str(log)
        folder = str((out / name).resolve()) if remote else str(out / name)
        model_path = str(Path(model).resolve()) if remote and model else model
        tasks[i] = MapTask(log=log_path, out_dir=folder, model=model_path, seed=seed,
                           image_format=image_format, log_options=dict(log_options or {}),
                           align=align)
    outcomes: dict[int, LogOutcome] = {}
    if resume:
        for i, task in tasks.items():
            done = completed_outcome(task)
            if done is not None:
                outcomes[i] = done
    pending = {i: t for i, t in tasks.items() if i not in outcomes}
    bar = _progress(len(tasks), progress)
    bar.update(len(outcomes))

    def on_done(index: int, outcome: LogOutcome) -> None:
        outcomes[index] = outcome
        bar.update(1)

    try:
        if not pending:
            pass
        elif scheduler is None:
            run_local(pending, task_fn, jobs, on_done)
        else:
            from romap.batch.dask_runner import dask_client, run_dask  # noqa: PLC0415

            with dask_client(scheduler, jobs) as client:
                run_dask(pending, task_fn, client, on_done)
    finally:
        bar.close()
    ordered = [outcomes[i] for i in sorted(tasks)]
    for outcome, log in zip(ordered, logs, strict=True):
        outcome.log = str(log)
    write_summary(out, ordered, scheduler=scheduler or f"local pool ({jobs} processes)")
    return BatchResult(ordered, out / "summary.json")
