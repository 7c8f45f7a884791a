"""GeoJSON export: a FeatureCollection in map-frame metres that GIS and web tools open.

One ``LineString`` Feature per segment (properties: id, label, true_label, marginals, hallway,
region, side, length) and one ``Polygon`` Feature per region or hallway outline. Coordinates
are the map frame's x/y in metres, not longitude/latitude: RFC 7946 allows another coordinate
reference only by prior arrangement, so the collection says so in its ``romap`` member.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np

from romap.errors import RomapError
from romap.export.outlines import region_outlines
from romap.io.atomic import atomic_write_text
from romap.labels import UNLABELLED, Label
from romap.segment_map import NO_HALLWAY, NO_REGION, SegmentMap

GEOJSON_EXPORT_VERSION = 1
_SIDES = {1: "left", -1: "right"}


def label_name(code: int) -> str | None:
    """``"Wall"``, ``"Door"``, ``"Other"`` or None for an unlabelled segment."""
    return None if int(code) == UNLABELLED else Label(int(code)).name.capitalize()


def _segment_feature(seg_map: SegmentMap, i: int) -> dict[str, Any]:
    hallway = int(seg_map.hallways[i])
    region = NO_REGION if seg_map.regions is None else int(seg_map.regions[i])
    marginals = None
    if seg_map.marginals is not None and int(seg_map.labels[i]) != UNLABELLED:
        marginals = {label.name.capitalize(): float(seg_map.marginals[i, label])
                     for label in Label}
    props = {
        "kind": "segment",
        "id": seg_map.ids[i],
        "label": label_name(seg_map.labels[i]),
        "true_label": label_name(seg_map.true_labels[i]),
        "marginals": marginals,
        "hallway": None if hallway == NO_HALLWAY else hallway,
        "region": None if region == NO_REGION else region,
        "side": _SIDES.get(int(seg_map.sides[i])),
        "length_m": float(seg_map.lengths[i]),
    }
    coords = [seg_map.starts[i].tolist(), seg_map.ends[i].tolist()]
    return {"type": "Feature", "geometry": {"type": "LineString", "coordinates": coords},
            "properties": props}


def _outline_feature(name: str, ident: int, kind: str, outline: np.ndarray) -> dict[str, Any]:
    ring = [[float(x), float(y)] for x, y in outline]
    ring.append(ring[0])
    props = {"kind": kind, "id": ident, "name": name}
    if kind == "hallway":
        props["hallway"] = ident
    return {"type": "Feature", "geometry": {"type": "Polygon", "coordinates": [ring]},
            "properties": props}


def map_to_geojson(seg_map: SegmentMap) -> dict[str, Any]:
    """The FeatureCollection of ``seg_map`` as plain Python types."""
    features = [_outline_feature(*item) for item in region_outlines(seg_map)]
    features += [_segment_feature(seg_map, i) for i in range(len(seg_map))]
    return {
        "type": "FeatureCollection",
        "romap": {"export_version": GEOJSON_EXPORT_VERSION, "frame": seg_map.frame,
                  "units": "m", "coordinates": "map-frame x, y in metres (not WGS 84)",
                  "source": seg_map.source},
        "features": features,
    }


def write_geojson(seg_map: SegmentMap, path: str | Path) -> None:
    """Write ``seg_map`` as GeoJSON to ``path`` atomically."""
    if not (np.isfinite(seg_map.starts).all() and np.isfinite(seg_map.ends).all()):
        msg = f"{path}: cannot write a map with non-finite coordinates as GeoJSON"
        raise RomapError(msg)
    try:
        text = json.dumps(map_to_geojson(seg_map), allow_nan=False, indent=1)
    except ValueError as err:
        msg = f"{path}: cannot write a map with non-finite numbers as GeoJSON ({err})"
        raise RomapError(msg) from err
    atomic_write_text(path, text + "\n")
