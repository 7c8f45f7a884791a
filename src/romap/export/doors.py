"""Door lists for navigation: per door its centre, width, normal, hallway/region and confidence.

A door is a segment labelled Door (predicted labels, or the true ones with ``truth=True``).
The normal is the unit vector across the door that points into its hallway (towards the
hallway's centre line), so a robot at ``centre + d * normal`` stands in the corridor facing the
door; without a hallway frame it is the segment direction turned left. Confidence is the Door
marginal, or None when the map has no marginals (or for true doors).
"""

from __future__ import annotations

import csv
import io
import json
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from romap.errors import InputError, RomapError
from romap.io.atomic import atomic_write_text
from romap.labels import Label
from romap.segment_map import NO_HALLWAY, NO_REGION, SegmentMap

DOOR_LIST_VERSION = 1


@dataclass(frozen=True)
class Door:
    """One door of a map, in metres in the map frame."""

    id: str
    centre: tuple[float, float]
    width: float
    normal: tuple[float, float]
    start: tuple[float, float]
    end: tuple[float, float]
    hallway: int | None
    region: int | None
    confidence: float | None


def _normal_into_hallway(seg_map: SegmentMap, i: int, direction: np.ndarray) -> np.ndarray:
    normal = np.array([-direction[1], direction[0]])
    frame = seg_map.frames.get(int(seg_map.hallways[i]))
    if frame is None:
        return normal
    centre = 0.5 * (seg_map.starts[i] + seg_map.ends[i])
    v = float(frame.to_frame(centre)[1])  # offset from the centre line, left positive
    towards_axis = -np.sign(v) * np.asarray(frame.normal)
    if not np.any(towards_axis):
        return normal
    return normal if float(normal @ towards_axis) >= 0 else -normal


def find_doors(seg_map: SegmentMap, *, truth: bool = False) -> list[Door]:
    """The doors of ``seg_map`` in segment order (predicted doors unless ``truth``)."""
    labels = seg_map.true_labels if truth else seg_map.labels
    doors = []
    for i in np.flatnonzero(labels == int(Label.DOOR)):
        start, end = seg_map.starts[i], seg_map.ends[i]
        width = float(np.hypot(*(end - start)))
        direction = (end - start) / width if width > 0 else np.array([1.0, 0.0])
        normal = _normal_into_hallway(seg_map, int(i), direction)
        hallway = int(seg_map.hallways[i])
        region = NO_REGION if seg_map.regions is None else int(seg_map.regions[i])
        confidence = None
        if not truth and seg_map.marginals is not None:
            confidence = float(seg_map.marginals[i, int(Label.DOOR)])
        centre = 0.5 * (start + end)
        doors.append(Door(
            id=seg_map.ids[i], centre=(float(centre[0]), float(centre[1])), width=width,
            normal=(float(normal[0]), float(normal[1])),
            start=(float(start[0]), float(start[1])), end=(float(end[0]), float(end[1])),
            hallway=None if hallway == NO_HALLWAY else hallway,
            region=None if region == NO_REGION else region, confidence=confidence))
    return doors


CSV_COLUMNS = ("id", "centre_x", "centre_y", "width", "normal_x", "normal_y", "start_x",
               "start_y", "end_x", "end_y", "hallway", "region", "confidence")


def doors_to_csv(doors: list[Door]) -> str:
    """CSV text, one door per row, empty cells for missing values."""
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(CSV_COLUMNS)
    for d in doors:
        writer.writerow([d.id, *d.centre, d.width, *d.normal, *d.start, *d.end,
                         "" if d.hallway is None else d.hallway,
                         "" if d.region is None else d.region,
                         "" if d.confidence is None else d.confidence])
    return buffer.getvalue()


def doors_to_json(doors: list[Door], *, source: str = "", frame: str = "map") -> str:
    """JSON document ``{"format": "romap-doors", "version", "frame", "units", "doors": [...]}``."""
    doc = {"format": "romap-doors", "version": DOOR_LIST_VERSION, "frame": frame, "units": "m",
           "source": source, "doors": [asdict(d) for d in doors]}
    return json.dumps(doc, indent=1, allow_nan=False) + "\n"


def write_doors(doors: list[Door], path: str | Path, *, source: str = "",
                frame: str = "map") -> None:
    """Write a door list to ``.json`` or ``.csv`` atomically."""
    suffix = Path(path).suffix.lower()
    if suffix not in (".json", ".csv"):
        shown = repr(suffix) if suffix else "no extension"
        raise InputError(path, f"unknown door list extension {shown}, expected .json or .csv")
    try:
        text = doors_to_json(doors, source=source, frame=frame) if suffix == ".json" \
            else doors_to_csv(doors)
    except ValueError as err:
        raise RomapError(f"{path}: cannot write non-finite numbers ({err})") from err
    atomic_write_text(path, text)
