"""One log of a batch: map it into its folder and report what happened, never raise.

A log's folder is complete when ``result.json`` is in it: written last, atomically, after
``map.json`` and the pictures, so ``--resume`` can trust it.
"""

from __future__ import annotations

import json
import time
import traceback
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from romap.errors import RomapError

#: Written last into each log's folder; its presence marks the folder complete.
RESULT_FILE = "result.json"
#: Log name endings dropped to name its output folder.
_LOG_SUFFIXES = (".gz", ".bz2", ".xz", ".log", ".carmen", ".bag", ".db3", ".mcap")


@dataclass(frozen=True)
class LogJob:
    """What a worker needs to map one log: paths as strings (they cross process boundaries)."""

    log: str
    out_dir: str
    model: str | None = None
    seed: int = 0
    pictures: str = "all"
    image_format: str = "png"
    log_options: dict[str, Any] = field(default_factory=dict)


def output_names(logs: list[str]) -> list[str]:
    """A distinct folder name per log: its file name without log endings, ``-2``, ``-3``... for
    repeats (``a/run.log`` and ``b/run.log`` give ``run`` and ``run-2``)."""
    seen: Counter[str] = Counter()
    names = []
    for log in logs:
        stem = Path(log.rstrip("/")).name
        while stem.lower().endswith(_LOG_SUFFIXES) and "." in stem:
            stem = stem.rsplit(".", 1)[0]
        stem = stem or "log"
        seen[stem] += 1
        names.append(stem if seen[stem] == 1 else f"{stem}-{seen[stem]}")
    return names


def completed(out_dir: str | Path) -> dict[str, Any] | None:
    """The record of a completed, successful earlier run in ``out_dir``, else None."""
    path = Path(out_dir) / RESULT_FILE
    try:
        record = json.loads(path.read_text())
    except (OSError, ValueError):
        return None
    return record if isinstance(record, dict) and record.get("status") == "ok" else None


def failure(log: str, message: str, seconds: float = 0.0) -> dict[str, Any]:
    """The record of a log that could not be mapped."""
    return {"log": log, "status": "failed", "error": message, "seconds": round(seconds, 3),
            "scans": None, "segments": None, "labelled_share": None, "alignment_score": None}


def map_one(job: LogJob) -> dict[str, Any]:
    """Map ``job.log`` into ``job.out_dir`` (as ``romap map``) and return its summary record;
    errors become a ``failed`` record with a one-line message."""
    from romap import pipeline  # noqa: PLC0415  (heavy; workers import it once)
    from romap.io.atomic import atomic_write_text  # noqa: PLC0415

    start = time.perf_counter()
    try:
        labeler = pipeline.resolve_labeler(job.model)
        if hasattr(labeler, "seed"):
            labeler.seed = job.seed
        result = pipeline.map_log(job.log, job.out_dir, labeler, image_format=job.image_format,
                                  log_options=job.log_options, pictures=job.pictures)
    except RomapError as err:
        return failure(job.log, str(err), time.perf_counter() - start)
    except Exception as err:  # one bad log must not stop the batch
        where = traceback.extract_tb(err.__traceback__)[-1]
        message = (f"{job.log}: unexpected {type(err).__name__}: {err} "
                   f"(at {Path(where.filename).name}:{where.lineno})")
        return failure(job.log, message, time.perf_counter() - start)
    seg_map = result.seg_map
    n = len(seg_map)
    record = {"log": job.log, "status": "ok", "error": None,
              "seconds": round(time.perf_counter() - start, 3),
              "scans": result.n_scans, "segments": n,
              "labelled_share": round(float((seg_map.labels >= 0).mean()), 4) if n else 0.0,
              "alignment_score": None}
    atomic_write_text(Path(job.out_dir) / RESULT_FILE, json.dumps(record, indent=2) + "\n")
    return record

