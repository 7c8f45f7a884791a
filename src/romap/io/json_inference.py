"""map.json's optional per-segment ``inference`` key: how the segment's unit was labelled.

``"exact"`` (exact enumeration of the unit's labellings), ``"sampled"`` (sampled until the
convergence rule held), ``"unconverged"`` (the sampling cap was reached first) or null (not
labelled, or labelled by a labeller that does not say). The key is written only for maps whose
labeller reported it, so maps labelled otherwise are written byte for byte as before; readers of
format version 3 accept it, and files without it read as before.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from romap.errors import InputError
from romap.segment_map import INFERENCE_METHODS, NO_INFERENCE, SegmentMap


def inference_of(seg_map: SegmentMap, i: int) -> str | None:
    """The ``inference`` value of segment ``i`` (None: null)."""
    code = int(seg_map.inference[i]) if seg_map.inference is not None else NO_INFERENCE
    return None if code == NO_INFERENCE else INFERENCE_METHODS[code]


def read_inference(path: str | Path | None, items: list[Any]) -> np.ndarray | None:
    """(N,) codes from the segment objects' ``inference`` keys; None when no segment has one.
    A value other than the names or null raises :class:`InputError` naming the segment."""
    if not any(isinstance(item, dict) and "inference" in item for item in items):
        return None
    codes = np.full(len(items), NO_INFERENCE, dtype=np.int8)
    for k, item in enumerate(items):
        value = item.get("inference")
        if value is None:
            continue
        if value not in INFERENCE_METHODS:
            msg = (f"segment {item.get('id')!r} inference must be one of "
                   f"{', '.join(INFERENCE_METHODS)} or null, got {value!r}")
            raise InputError(path, msg, getattr(item, "line", None))
        codes[k] = INFERENCE_METHODS.index(value)
    return codes


__all__ = ["inference_of", "read_inference"]
