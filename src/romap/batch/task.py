"""One log of a batch: map it exactly as ``romap map`` does, and report what happened.

:func:`map_one` runs in a worker process (joblib or Dask). It never raises: a bad log becomes a
``failed`` :class:`LogOutcome` carrying the one-line message ``romap map`` would print. After
success it writes ``batch-entry.json`` into the log's folder, which ``--resume`` trusts.
"""

from __future__ import annotations

import contextlib
import json
import math
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

from romap.errors import RomapError
from romap.io.atomic import atomic_write_text

#: File, in each log's output folder, that marks the folder as complete for ``--resume``.
ENTRY_FILE = "batch-entry.json"


@dataclass(frozen=True)
class MapTask:
    """Everything a worker needs to map one log (plain, picklable values only)."""

    log: str
    out_dir: str
    model: str | None = None
    seed: int = 0
    image_format: str = "png"
    log_options: dict[str, Any] = field(default_factory=dict)
    align: bool = False


@dataclass
class LogOutcome:
    """One row of the batch summary."""

    log: str
    out_dir: str
    status: str  # "ok" or "failed"
    error: str | None = None
    seconds: float = 0.0
    scans: int | None = None
    segments: int | None = None
    labelled_share: float | None = None
    alignment_score: float | None = None
    resumed: bool = False
    warnings: list[str] = field(default_factory=list)

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready dictionary."""
        return asdict(self)


def log_identity(log: str | Path) -> dict[str, Any]:
    """What identifies a log file's content for ``--resume``: absolute path, size, mtime."""
    path = Path(log).resolve()
    try:
        stat = path.stat()
    except OSError:
        return {"path": str(path), "size": None, "mtime_ns": None}
    return {"path": str(path), "size": stat.st_size, "mtime_ns": stat.st_mtime_ns}


def map_one(task: MapTask) -> LogOutcome:
    """Map ``task.log`` into ``task.out_dir`` as ``romap map`` does; never raises."""
    from romap import pipeline  # noqa: PLC0415  (heavy imports in the worker only)

    start = time.perf_counter()
    outcome = LogOutcome(log=task.log, out_dir=task.out_dir, status="failed")
    existed = Path(task.out_dir).exists()
    try:
        labeler = pipeline.resolve_labeler(task.model)
        if hasattr(labeler, "seed"):
            labeler.seed = task.seed
        result = pipeline.map_log(task.log, task.out_dir, labeler,
                                  image_format=task.image_format,
                                  log_options=dict(task.log_options), align=task.align)
    except RomapError as err:
        outcome.error = str(err)
    except MemoryError:
        outcome.error = f"{task.log}: out of memory while mapping"
    except Exception as err:
        outcome.error = f"{task.log}: unexpected {type(err).__name__}: {err}"
    else:
        seg_map = result.seg_map
        outcome.status = "ok"
        outcome.scans = result.n_scans
        outcome.segments = len(seg_map)
        outcome.labelled_share = (float((seg_map.labels >= 0).mean()) if len(seg_map)
                                  else 0.0)
        score = result.misalignment_score
        outcome.alignment_score = float(score) if math.isfinite(score) else None
        outcome.warnings = [w.replace("\n", " ") for w in result.warnings]
    outcome.error = None if outcome.error is None else outcome.error.replace("\n", " ")
    outcome.seconds = time.perf_counter() - start
    if outcome.status != "ok" and not existed:
        _remove_if_empty(Path(task.out_dir))
    if outcome.status == "ok":
        entry = {"log": log_identity(task.log), "align": task.align,
                 "outcome": outcome.to_dict()}
        try:
            atomic_write_text(Path(task.out_dir) / ENTRY_FILE, json.dumps(entry, indent=1))
        except RomapError as err:
            outcome.status, outcome.error = "failed", str(err)
    return outcome


def _remove_if_empty(folder: Path) -> None:
    """Leave no empty folder behind for a log that failed (one made by this run only)."""
    with contextlib.suppress(OSError):  # not empty, or never made: leave it
        folder.rmdir()


def completed_outcome(task: MapTask) -> LogOutcome | None:
    """The recorded outcome when ``task.out_dir`` already holds a complete map of the same log
    (same path, size and modification time) made with the same ``align``, else None."""
    folder = Path(task.out_dir)
    try:
        entry = json.loads((folder / ENTRY_FILE).read_text(encoding="utf-8"))
        recorded = LogOutcome(**entry["outcome"])
    except (OSError, ValueError, TypeError, KeyError):
        return None
    if (entry.get("log") != log_identity(task.log) or recorded.status != "ok"
            or entry.get("align", False) != task.align):
        return None
    if not (folder / "map.json").is_file():
        return None
    recorded.resumed = True
    return recorded
