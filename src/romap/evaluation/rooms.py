"""Room segmentation scores of ipa_room_segmentation, and doorway recall / precision.

Both inputs are label images over the same grid: per cell the id of a true room (``truth``) or
of a found region (``found``), negative for none. With ``a`` the cell area:

* **recall**: per true room (of at least ``min_area`` m²) the share of its cells that lie in the
  found region overlapping it most, averaged over true rooms;
* **precision**: per found region (of at least ``min_area`` m²) the share of its cells that lie in
  the true room overlapping it most, averaged over found regions.

Rooms and regions under ``min_area`` (1 m², as in ipa's evaluation) are left out of both
averages. Doorways are matched one to one (Hungarian assignment on distance) and a pair counts
when the centres are at most ``radius`` (0.5 m) apart: recall = matched / true doorways,
precision = matched / found doorways.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import linear_sum_assignment


@dataclass(frozen=True)
class RoomScores:
    """Recall and precision (fractions) and how many rooms / regions they average over."""

    recall: float
    precision: float
    n_true: int
    n_found: int


@dataclass(frozen=True)
class DoorwayScores:
    """Doorway recall and precision (fractions), matched pairs, true and found counts."""

    recall: float
    precision: float
    matched: int
    n_true: int
    n_found: int


def _overlap(truth: np.ndarray, found: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Overlap counts ``[t, f]`` of the true and found ids (compacted) and their cell counts."""
    t_ids, t_idx = np.unique(truth, return_inverse=True)
    f_ids, f_idx = np.unique(found, return_inverse=True)
    counts = np.zeros((len(t_ids), len(f_ids)), dtype=np.int64)
    np.add.at(counts, (t_idx.ravel(), f_idx.ravel()), 1)
    return counts, t_ids, f_ids


def room_scores(truth: np.ndarray, found: np.ndarray, cell_area: float,
                min_area: float = 1.0) -> RoomScores:
    """ipa's recall and precision of ``found`` regions against ``truth`` rooms (see above)."""
    truth, found = np.asarray(truth), np.asarray(found)
    if truth.shape != found.shape:
        msg = f"truth and found label images differ in shape: {truth.shape} vs {found.shape}"
        raise ValueError(msg)
    counts, t_ids, f_ids = _overlap(truth, found)
    t_real, f_real = t_ids >= 0, f_ids >= 0
    t_size, f_size = counts.sum(axis=1), counts.sum(axis=0)
    t_keep = t_real & (t_size * cell_area >= min_area)
    f_keep = f_real & (f_size * cell_area >= min_area)
    inner = counts[np.ix_(t_real, f_real)]
    best_for_true = inner.max(axis=1) if inner.shape[1] else np.zeros(inner.shape[0])
    best_for_found = inner.max(axis=0) if inner.shape[0] else np.zeros(inner.shape[1])
    recall = best_for_true[t_keep[t_real]] / t_size[t_keep]
    precision = best_for_found[f_keep[f_real]] / f_size[f_keep]
    return RoomScores(float(recall.mean()) if recall.size else float("nan"),
                      float(precision.mean()) if precision.size else float("nan"),
                      int(t_keep.sum()), int(f_keep.sum()))


def doorway_scores(truth: np.ndarray, found: np.ndarray, radius: float = 0.5) -> DoorwayScores:
    """Doorway recall and precision: (T, 2) true and (F, 2) found centres in metres."""
    t = np.asarray(truth, dtype=float).reshape(-1, 2)
    f = np.asarray(found, dtype=float).reshape(-1, 2)
    matched = 0
    if len(t) and len(f):
        dist = np.hypot(*(t[:, None, :] - f[None, :, :]).transpose(2, 0, 1))
        cost = np.where(dist <= radius, dist, 1e6)
        rows, cols = linear_sum_assignment(cost)
        matched = int(np.sum(dist[rows, cols] <= radius))
    return DoorwayScores(matched / len(t) if len(t) else float("nan"),
                         matched / len(f) if len(f) else float("nan"), matched, len(t), len(f))
