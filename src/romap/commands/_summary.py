"""Summary lines the map-making verbs print: what was read, skipped, labelled and left out."""

from __future__ import annotations

import numpy as np

from romap.labels import Label
from romap.segment_map import NO_HALLWAY, NO_REGION, SegmentMap


def map_summary_lines(seg_map: SegmentMap, *, n_scans: int | None = None,
                      skipped: dict[str, int] | None = None) -> list[str]:
    """``N scans read, K lines skipped (...)`` and ``S segments in H hallways: L labelled
    (W, D, O), U unlabelled (in no hallway)`` (regions instead of hallways when the map has
    them)."""
    lines = []
    if n_scans is not None:
        skipped = skipped or {}
        total = sum(skipped.values())
        kinds = ", ".join(f"{n} {k}" for k, n in sorted(skipped.items()))
        lines.append(f"{n_scans} scans read, {total} log lines skipped"
                     + (f" ({kinds})" if total else ""))
    labelled = seg_map.labels >= 0
    counts = ", ".join(f"{int(np.sum(seg_map.labels == lab))} {lab.code}" for lab in Label)
    if seg_map.regions is not None and seg_map.region_table:
        kinds = [r.kind for r in seg_map.region_table.values()]
        where = (f"{len(kinds)} regions ({kinds.count('hallway')} hallways, "
                 f"{kinds.count('room')} rooms, {kinds.count('hall')} halls)")
        outside, part = int(np.sum(seg_map.regions == NO_REGION)), "region"
    else:
        n_halls = len(seg_map.hallway_ids)
        where = f"{n_halls} hallway{'s' * (n_halls != 1)}"
        outside, part = int(np.sum(seg_map.hallways == NO_HALLWAY)), "hallway"
    lines.append(f"{len(seg_map)} segments in {where}: {int(labelled.sum())} labelled "
                 f"({counts}), {int((~labelled).sum())} unlabelled ({outside} in no {part})")
    return lines
