"""The batch summary: ``summary.json`` (an object with a ``logs`` list) and ``summary.csv``."""

from __future__ import annotations

import csv
import io
import json
from pathlib import Path

from romap.batch.task import LogOutcome
from romap.io.atomic import atomic_write_text

SUMMARY_VERSION = 1
COLUMNS = ("log", "out_dir", "status", "error", "seconds", "scans", "segments",
           "labelled_share", "alignment_score", "resumed", "warnings")


def summary_document(outcomes: list[LogOutcome], *, scheduler: str) -> dict:
    """The JSON-ready summary of a batch."""
    failed = sum(o.status != "ok" for o in outcomes)
    return {"format": "romap-batch-summary", "version": SUMMARY_VERSION, "scheduler": scheduler,
            "logs_ok": len(outcomes) - failed, "logs_failed": failed,
            "logs": [o.to_dict() for o in outcomes]}


def summary_csv(outcomes: list[LogOutcome]) -> str:
    """CSV text, one row per log, empty cells for missing values."""
    buffer = io.StringIO()
    writer = csv.DictWriter(buffer, fieldnames=COLUMNS, lineterminator="\n")
    writer.writeheader()
    for o in outcomes:
        row = {k: ("" if v is None else v) for k, v in o.to_dict().items()}
        row["warnings"] = "; ".join(o.warnings)
        writer.writerow(row)
    return buffer.getvalue()


def write_summary(out_dir: str | Path, outcomes: list[LogOutcome], *, scheduler: str) -> None:
    """Write ``summary.json`` and ``summary.csv`` into ``out_dir``, each atomically."""
    doc = summary_document(outcomes, scheduler=scheduler)
    atomic_write_text(Path(out_dir) / "summary.json", json.dumps(doc, indent=1) + "\n")
    atomic_write_text(Path(out_dir) / "summary.csv", summary_csv(outcomes))
