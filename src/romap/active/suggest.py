"""Suggestions of what to label: uncertain segments first, spread over hallway sides.

The score of a segment is the entropy (nats) of its marginals ``p(W), p(D), p(O)``: a label the
model is unsure of teaches it most. Greedy selection then spreads the picks: each segment
already chosen on the same hallway side (or, for segments without a side, the same hallway)
halves the score of the others there, so ten suggestions do not all fall on one wall. Segments
that already carry a true label, or belong to no hallway (the model never labels them), are
never suggested. Ties go to the longer segment, then to the lower index: the ranking is
deterministic.
"""

from __future__ import annotations

import numpy as np

from romap.errors import RomapError
from romap.segment_map import NO_HALLWAY, SegmentMap

#: Factor applied to a segment's score per pick already made in its hallway side.
SPREAD_FACTOR = 0.5


def marginal_entropy(marginals: np.ndarray) -> np.ndarray:
    """(N,) entropy in nats of each row of (N, 3) probabilities (0 log 0 = 0)."""
    p = np.clip(np.asarray(marginals, dtype=float), 0.0, 1.0)
    with np.errstate(divide="ignore", invalid="ignore"):
        terms = np.where(p > 0, -p * np.log(p), 0.0)
    return terms.sum(axis=1)


def rank_segments(seg_map: SegmentMap, n: int | None = None) -> list[int]:
    """Indices of up to ``n`` (all when None) segments to label, most informative first.

    Needs ``seg_map.marginals`` (from :meth:`romap.labeler.Labeler.predict`).
    """
    if seg_map.marginals is None:
        msg = "suggestions need the model's marginals: label the map first"
        raise RomapError(msg)
    candidates = (seg_map.true_labels < 0) & (seg_map.hallways != NO_HALLWAY)
    base = marginal_entropy(seg_map.marginals)
    groups = seg_map.hallways * 3 + (seg_map.sides.astype(np.int64) + 1)
    lengths = seg_map.lengths
    picks_in_group: dict[int, int] = {}
    chosen: list[int] = []
    left = set(np.flatnonzero(candidates).tolist())
    limit = len(left) if n is None else min(n, len(left))
    while len(chosen) < limit:
        best = max(left, key=lambda i: (base[i] * SPREAD_FACTOR ** picks_in_group.get(
            int(groups[i]), 0), lengths[i], -i))
        chosen.append(best)
        left.remove(best)
        picks_in_group[int(groups[best])] = picks_in_group.get(int(groups[best]), 0) + 1
    return chosen


def suggest_segments(seg_map: SegmentMap, labeler: object, n: int | None = None) -> list[str]:
    """Ids of the ``n`` segments to label next, ranked with ``labeler``'s marginals.

    ``labeler`` is anything with ``predict(map) -> map`` giving marginals (a fitted Labeler).
    """
    from romap.pipeline import label_hallways  # noqa: PLC0415 - pipeline imports much

    labelled = label_hallways(seg_map, labeler)  # type: ignore[arg-type]
    return [seg_map.ids[i] for i in rank_segments(labelled, n)]
