"""``romap stats MAP``: segments per hallway and label, lengths per label, hallway widths."""

from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import Any

import numpy as np

from romap.commands._common import add_quiet, add_scale, add_verb
from romap.io.formats import read_map
from romap.labels import LABEL_CODES
from romap.segment_map import NO_HALLWAY, SegmentMap

_KINDS = (("true", "true_labels"), ("predicted", "labels"))


def _counts(labels: np.ndarray) -> dict[str, int]:
    counts = {code: int(np.sum(labels == k)) for k, code in enumerate(LABEL_CODES)}
    counts["none"] = int(np.sum(labels < 0))
    return counts


def _lengths(lengths: np.ndarray) -> dict[str, float | int | None]:
    if len(lengths) == 0:
        return {"count": 0, "mean": None, "std": None, "min": None, "max": None}
    return {"count": len(lengths), "mean": float(lengths.mean()), "std": float(lengths.std()),
            "min": float(lengths.min()), "max": float(lengths.max())}


def map_stats(seg_map: SegmentMap, name: str | None = None) -> dict[str, Any]:
    """Counts and length statistics of a map as a JSON-ready dictionary (lengths in metres).

    ``name`` is reported as the map's file (default ``seg_map.source``).

    ``std`` is the population standard deviation. ``hallways`` has one entry per hallway plus
    one named ``none`` for segments in no hallway (not counted in ``n_hallways``). Label kinds
    without any label are left out.
    """
    kinds = [(kind, getattr(seg_map, attr)) for kind, attr in _KINDS
             if np.any(getattr(seg_map, attr) >= 0)]
    lengths = seg_map.lengths
    hallways = []
    groups = [(f"L{h}", h) for h in seg_map.hallway_ids]
    if np.any(seg_map.hallways == NO_HALLWAY):
        groups.append(("none", NO_HALLWAY))
    for hall_name, h in groups:
        mask = seg_map.hallways == h
        frame = seg_map.frames.get(h)
        entry: dict[str, Any] = {"hallway": hall_name, "segments": int(mask.sum()),
                                 "width_m": None if frame is None else float(frame.width)}
        for kind, labels in kinds:
            entry[kind] = _counts(labels[mask])
        hallways.append(entry)
    stats: dict[str, Any] = {"file": seg_map.source if name is None else name,
                             "segments": len(seg_map), "n_hallways": len(seg_map.hallway_ids),
                             "hallways": hallways}
    for kind, labels in kinds:
        stats[f"{kind}_labels"] = _counts(labels)
        stats[f"{kind}_lengths_m"] = {code: _lengths(lengths[labels == k])
                                      for k, code in enumerate(LABEL_CODES)}
    if len(kinds) == 2:
        both = (seg_map.labels >= 0) & (seg_map.true_labels >= 0)
        stats["agreement"] = {"compared": int(both.sum()), "correct": int(
            np.sum(both & (seg_map.labels == seg_map.true_labels)))}
    return stats


def _table(rows: list[list[str]]) -> list[str]:
    widths = [max(len(r[i]) for r in rows) for i in range(len(rows[0]))]
    return ["  ".join(c.ljust(w) for c, w in zip(r, widths, strict=True)).rstrip() for r in rows]


def _num(value: float | None, digits: int = 3) -> str:
    return "-" if value is None else f"{value:.{digits}f}"


def format_stats(stats: dict[str, Any]) -> str:
    """The human-readable report of :func:`map_stats`."""
    names = [h["hallway"] for h in stats["hallways"] if h["hallway"] != "none"]
    hall_text = f"{len(names)} hallway{'s' * (len(names) != 1)}"
    if names:
        hall_text += f" ({', '.join(names)})"
    outside = sum(h["segments"] for h in stats["hallways"] if h["hallway"] == "none")
    if outside:
        hall_text += f", {outside} in no hallway"
    lines = [f"{Path(stats['file']).name or 'map'}: {stats['segments']} segments in {hall_text}"]
    kinds = [kind for kind, _ in _KINDS if f"{kind}_labels" in stats]
    codes = [*LABEL_CODES, "none"]
    for kind in kinds:
        counts = stats[f"{kind}_labels"]
        shown = [f"{counts[c]} {c}" for c in codes if c != "none" or counts[c]]
        lines.append(f"{kind} labels: {', '.join(shown)}")
    if "agreement" in stats:
        agree = stats["agreement"]
        share = 100.0 * agree["correct"] / max(agree["compared"], 1)
        lines.append(f"predicted = true for {agree['correct']} of {agree['compared']} "
                     f"({share:.1f} %)")
    shown_codes = {kind: [c for c in codes if c != "none" or stats[f"{kind}_labels"][c]]
                   for kind in kinds}
    header = ["hallway", "segments", "width_m"]
    for kind in kinds:
        header += [f"{kind[:4]}_{c}" for c in shown_codes[kind]]
    rows = [header]
    for entry in stats["hallways"]:
        row = [entry["hallway"], str(entry["segments"]), _num(entry["width_m"], 2)]
        for kind in kinds:
            row += [str(entry[kind][c]) for c in shown_codes[kind]]
        rows.append(row)
    lines += ["", *_table(rows)]
    for kind in kinds:
        rows = [["label", "count", "mean_m", "std_m", "min_m", "max_m"]]
        for code, s in stats[f"{kind}_lengths_m"].items():
            rows.append([code, str(s["count"]), *(_num(s[k]) for k in ("mean", "std", "min",
                                                                          "max"))])
        lines += ["", f"segment length by {kind} label (metres):", *_table(rows)]
    return "\n".join(lines) + "\n"


def register(subparsers: argparse._SubParsersAction) -> None:
    """Add the ``stats`` verb."""
    parser = add_verb(subparsers, "stats", "count segments per hallway and label, and "
                      "summarise segment lengths (metres) per label")
    parser.add_argument("map", metavar="MAP", help="segment map file (.map, .json or .csv)")
    add_scale(parser)
    parser.add_argument("--json", action="store_true",
                        help="print the statistics as one JSON document instead of tables")
    add_quiet(parser)  # the statistics are the result and still print
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Print the statistics of one map."""
    stats = map_stats(read_map(args.map, scale=args.scale), name=str(args.map))
    if args.json:
        print(json.dumps(stats, indent=2))
    else:
        print(format_stats(stats), end="")
    return 0
