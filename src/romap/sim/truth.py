"""Ground truth for extracted segments, and scores of extraction and labelling against a world.

Association is geometric, so it works on any :class:`~romap.segment_map.SegmentMap` in the
world's frame (the output of the extraction pipeline, or a hand-made map): each segment is sampled
every ``step`` metres; each sample point goes to the nearest world surface within ``tolerance``;
the segment takes the label of the surface most of its points went to. A segment none of whose
points is near any surface is *spurious* and is labelled Other (anything that is not a wall or a
door is Other in the paper's labelling).

Extraction scores count, over the world surfaces that could be seen (long enough and, when the
simulator's beam hits are given, hit often enough):

* *missed*: less than ``min_coverage`` of the surface's length lies near points of segments;
* *merged*: a segment covering it also covers at least ``min_piece`` metres of another surface;
* *split*: two or more segments each cover at least ``min_piece`` metres of it;
* *recovered*: covered, neither merged nor split (one segment for one surface).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from romap.labels import N_LABELS, Label
from romap.segment_map import SegmentMap
from romap.sim.world import Surfaces, World

#: Defaults (metres, fractions); see :func:`associate` and :func:`extraction_scores`.
STEP, TOLERANCE, MIN_LENGTH, MIN_COVERAGE, MIN_PIECE, MIN_HITS = 0.05, 0.15, 0.3, 0.5, 0.2, 10


@dataclass(frozen=True)
class Association:
    """Which world surface each segment's sample points lie on.

    Attributes:
        surface: (N,) index of the majority surface of each segment, -1 when spurious.
        share: (N,) fraction of the segment's sample points on that surface.
        point_segment, point_surface, point_param: per sample point, its segment, nearest
            surface within tolerance (-1 none) and position along that surface in [0, 1].
        step: spacing of the sample points, metres.
    """

    surface: np.ndarray
    share: np.ndarray
    point_segment: np.ndarray
    point_surface: np.ndarray
    point_param: np.ndarray
    step: float


def point_segment_distance(points: np.ndarray, starts: np.ndarray,
                           ends: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Distances (P, M) from points to segments and the clamped parameters (P, M) in [0, 1]."""
    p = np.asarray(points, float)[:, None, :]
    a = np.asarray(starts, float)[None]
    e = np.asarray(ends, float)[None] - a
    ee = np.sum(e * e, axis=-1)
    s = np.clip(np.sum((p - a) * e, axis=-1) / np.where(ee > 0, ee, 1.0), 0.0, 1.0)
    d = np.hypot(*np.moveaxis(p - (a + s[..., None] * e), -1, 0))
    return d, s


def _surfaces(world: World | Surfaces) -> Surfaces:
    return world.surfaces() if isinstance(world, World) else world


def associate(seg_map: SegmentMap, world: World | Surfaces, *, step: float = STEP,
              tolerance: float = TOLERANCE, visible: np.ndarray | None = None) -> Association:
    """Sample each segment every ``step`` m and match the points to surfaces within
    ``tolerance`` m (defaults 0.05 and 0.15).

    ``visible`` (M,) bool, when given, restricts matching to surfaces the laser saw (e.g.
    ``hit_counts(...) > 0``): the hidden back of a box standing against a wall must not take the
    wall's points.
    """
    surf = _surfaces(world)
    hidden = None if visible is None else ~np.asarray(visible, bool)
    counts = np.maximum(np.ceil(seg_map.lengths / step).astype(int), 1) + 1
    seg_of = np.repeat(np.arange(len(seg_map)), counts)
    t = np.concatenate([np.linspace(0.0, 1.0, c) for c in counts]) if len(seg_map) else np.zeros(0)
    pts = seg_map.starts[seg_of] + t[:, None] * seg_map.vectors[seg_of]
    nearest = np.full(len(pts), -1, dtype=np.int64)
    param = np.zeros(len(pts))
    chunk = max(1, 1_000_000 // max(len(surf), 1))
    for lo in range(0, len(pts), chunk):
        d, s = point_segment_distance(pts[lo:lo + chunk], surf.starts, surf.ends)
        if d.shape[1] == 0:
            break
        if hidden is not None:
            d[:, hidden] = np.inf
        k = np.argmin(d, axis=1)
        rows = np.arange(len(k))
        close = d[rows, k] <= tolerance
        nearest[lo:lo + chunk] = np.where(close, k, -1)
        param[lo:lo + chunk] = s[rows, k]
    surface = np.full(len(seg_map), -1, dtype=np.int64)
    share = np.zeros(len(seg_map))
    for j in range(len(seg_map)):
        mine = nearest[seg_of == j]
        hit = mine[mine >= 0]
        if hit.size:
            values, n = np.unique(hit, return_counts=True)
            surface[j] = values[np.argmax(n)]
            share[j] = n.max() / len(mine)
    return Association(surface, share, seg_of, nearest, param, step)


def assign_truth(seg_map: SegmentMap, world: World | Surfaces, *, step: float = STEP,
                 tolerance: float = TOLERANCE, visible: np.ndarray | None = None,
                 ) -> tuple[SegmentMap, Association]:
    """A copy of ``seg_map`` with ``true_labels`` from the world, and the association
    (arguments as for :func:`associate`)."""
    surf = _surfaces(world)
    assoc = associate(seg_map, surf, step=step, tolerance=tolerance, visible=visible)
    labels = np.where(assoc.surface >= 0, surf.labels[np.maximum(assoc.surface, 0)],
                      int(Label.OTHER)).astype(np.int8)
    return replace(seg_map, true_labels=labels), assoc


def extraction_scores(seg_map: SegmentMap, world: World | Surfaces,
                      assoc: Association | None = None, *, hit_counts: np.ndarray | None = None,
                      min_length: float = MIN_LENGTH, min_hits: int = MIN_HITS,
                      min_coverage: float = MIN_COVERAGE, min_piece: float = MIN_PIECE,
                      only: np.ndarray | None = None) -> dict[str, object]:
    """Counts of recovered / split / merged / missed surfaces, overall and per label.

    Surfaces shorter than ``min_length`` m, or with fewer than ``min_hits`` beam returns when
    ``hit_counts`` (M,) is given, are not scored, nor those outside the (M,) bool mask ``only``
    (e.g. :func:`in_hallway_band`). Also reports the spurious segments and, for
    recovered surfaces, the median and maximum angle (degrees) and endpoint-to-line offset
    (metres) of their segment.
    """
    surf = _surfaces(world)
    if assoc is None:
        visible = None if hit_counts is None else np.asarray(hit_counts) > 0
        assoc = associate(seg_map, surf, visible=visible)
    m = len(surf)
    scored = surf.lengths >= min_length
    if hit_counts is not None:
        scored &= np.asarray(hit_counts) >= min_hits
    if only is not None:
        scored &= np.asarray(only, bool)
    ok = assoc.point_surface >= 0
    # metres of each segment on each surface
    on = np.zeros((len(seg_map), m))
    np.add.at(on, (assoc.point_segment[ok], assoc.point_surface[ok]), assoc.step)
    pieces = on >= min_piece
    coverage = np.zeros(m)
    everything = np.ones(len(assoc.point_surface), bool)
    for k in np.flatnonzero(scored):
        coverage[k] = _coverage(assoc, surf, int(k), everything)
    covered = scored & (coverage >= min_coverage)
    multi = pieces[:, scored].sum(axis=1) >= 2  # segments spanning two scored surfaces
    merged = covered & (pieces[multi].sum(axis=0) > 0)
    split = covered & ~merged & (pieces.sum(axis=0) >= 2)
    recovered = covered & ~merged & ~split
    status = {"recovered": recovered, "split": split, "merged": merged,
              "missed": scored & ~covered}
    result: dict[str, object] = {"surfaces": int(scored.sum())}
    result.update({k: int(v.sum()) for k, v in status.items()})
    result["by_label"] = {
        lab.code: {"surfaces": int((scored & (surf.labels == lab)).sum()),
                   **{k: int((v & (surf.labels == lab)).sum()) for k, v in status.items()}}
        for lab in Label}
    result["segments"] = len(seg_map)
    result["spurious_segments"] = int((assoc.surface < 0).sum())
    result["merged_segments"] = int(multi.sum())
    angles, offsets = [], []
    for k in np.flatnonzero(recovered):
        j = int(np.argmax(on[:, k]))
        a, b = surf.starts[k], surf.ends[k]
        u = (b - a) / np.hypot(*(b - a))
        dj = seg_map.directions[j]
        angles.append(np.degrees(np.arccos(min(1.0, abs(float(u @ dj))))))
        rel = np.stack([seg_map.starts[j], seg_map.ends[j]]) - a
        offsets.append(float(np.max(np.abs(rel[:, 0] * u[1] - rel[:, 1] * u[0]))))
    result["angle_error_deg"] = _summary(angles)
    result["offset_error_m"] = _summary(offsets)
    return result


def _coverage(assoc: Association, surf: Surfaces, k: int, points: np.ndarray) -> float:
    """Fraction of surface ``k``'s length near the sample points selected by ``points``."""
    params = assoc.point_param[points & (assoc.point_surface == k)]
    bins = max(int(np.ceil(surf.lengths[k] / assoc.step)), 1)
    return len(np.unique(np.minimum((params * bins).astype(int), bins - 1))) / bins


def detection_scores(seg_map: SegmentMap, world: World | Surfaces, assoc: Association, *,
                     hit_counts: np.ndarray | None = None, only: np.ndarray | None = None,
                     min_length: float = MIN_LENGTH, min_hits: int = MIN_HITS,
                     min_coverage: float = MIN_COVERAGE) -> dict[str, dict[str, int]]:
    """Per label, how many scored surfaces (as in :func:`extraction_scores`) are *detected*:
    at least ``min_coverage`` of their length lies near segments *predicted* with their label.

    This is what a user sees: a door merged into a wall segment is not detected, whatever the
    segment's majority truth.
    """
    surf = _surfaces(world)
    scored = surf.lengths >= min_length
    if hit_counts is not None:
        scored &= np.asarray(hit_counts) >= min_hits
    if only is not None:
        scored &= np.asarray(only, bool)
    predicted = seg_map.labels[assoc.point_segment] if len(assoc.point_segment) else np.zeros(0)
    out = {}
    for lab in Label:
        ks = np.flatnonzero(scored & (surf.labels == lab))
        hits = sum(_coverage(assoc, surf, int(k), predicted == lab) >= min_coverage for k in ks)
        out[lab.code] = {"visible": len(ks), "detected": int(hits)}
    return out


def _summary(values: list[float]) -> dict[str, float]:
    if not values:
        return {"median": float("nan"), "max": float("nan")}
    return {"median": float(np.median(values)), "max": float(np.max(values))}


def labelling_scores(true_labels: np.ndarray, labels: np.ndarray) -> dict[str, object]:
    """Accuracy and the 3x3 confusion counts (rows true W, D, O; columns predicted)."""
    t, p = np.asarray(true_labels), np.asarray(labels)
    ok = (t >= 0) & (p >= 0)
    confusion = np.zeros((N_LABELS, N_LABELS), dtype=int)
    np.add.at(confusion, (t[ok], p[ok]), 1)
    n = int(ok.sum())
    return {"accuracy": float(np.trace(confusion) / n) if n else float("nan"), "segments": n,
            "confusion": confusion.tolist()}


def hit_counts(hits: np.ndarray, ranges: np.ndarray, n_surfaces: int) -> np.ndarray:
    """(M,) number of returned beams (finite range) that hit each surface; ``ranges`` holds
    the beams of ``hits`` in the same order (the log's flat ``beam_ranges``)."""
    hits = np.asarray(hits).reshape(-1)
    h = hits[np.isfinite(np.asarray(ranges).reshape(-1)) & (hits >= 0)]
    return np.bincount(h, minlength=n_surfaces)


def in_hallway_band(world: World, surfaces: Surfaces | None = None, *,
                    margin: float = 0.8) -> np.ndarray:
    """(M,) True for surfaces lying wholly within ``margin`` metres (default 0.8, beyond the
    deepest recess) of the walls of the world's first hallway, between its ends: what a
    hallway map holds. Rooms seen through open doors and the far parts of crossing corridors
    are outside."""
    surf = surfaces if surfaces is not None else world.surfaces()
    if not world.hallways:
        return np.ones(len(surf), bool)
    hall = world.hallways[0]
    ok = np.ones(len(surf), bool)
    for pts in (surf.starts, surf.ends):
        uv = hall.frame.to_frame(pts)
        ok &= (np.abs(uv[:, 1]) <= hall.frame.width / 2 + margin)
        ok &= (uv[:, 0] >= -margin) & (uv[:, 0] <= hall.length + margin)
    return ok
