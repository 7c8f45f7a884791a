"""``summary.json`` and ``summary.csv`` of a batch: one entry per log, in the order given."""

from __future__ import annotations

import csv
import io
import json
from pathlib import Path
from typing import Any

from romap.io.atomic import atomic_write_text

#: Fields of every log's entry, in the CSV's column order.
FIELDS = ("log", "folder", "status", "error", "seconds", "scans", "segments", "labelled_share",
          "alignment_score")


def write_summary(out_dir: Path, records: list[dict[str, Any]]) -> tuple[Path, Path]:
    """Write both files atomically; returns their paths."""
    entries = [{key: record.get(key) for key in FIELDS} for record in records]
    doc = {"logs": entries, "ok": sum(e["status"] == "ok" for e in entries),
           "failed": sum(e["status"] != "ok" for e in entries)}
    json_path = out_dir / "summary.json"
    atomic_write_text(json_path, json.dumps(doc, indent=2) + "\n")
    text = io.StringIO()
    writer = csv.DictWriter(text, fieldnames=FIELDS, lineterminator="\n")
    writer.writeheader()
    for entry in entries:
        writer.writerow({k: "" if v is None else v for k, v in entry.items()})
    csv_path = out_dir / "summary.csv"
    atomic_write_text(csv_path, text.getvalue())
    return json_path, csv_path
