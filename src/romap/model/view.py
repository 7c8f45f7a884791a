"""A labelling of one hallway with its Wall objects: what every template reads.

:class:`LabelView` bundles the instance, a label vector and the Wall statistics and lines that
follow from it, plus the per-segment geometry relative to the Wall line of the segment's side
(signed endpoint distances, indentation, angle), computed on demand for a subset of segments.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from romap.model.instance import HallwayInstance
from romap.model.walls import WallStats


@dataclass
class SideGeometry:
    """Geometry of segments ``idx`` relative to the Wall line of their own side.

    ``has`` is False for segments without a side or whose side has no Wall object; all other
    arrays are then 0 for that segment. Distances in metres, positive away from the hallway
    centre; ``angle`` in radians in [0, pi/2].
    """

    idx: np.ndarray
    has: np.ndarray
    da: np.ndarray
    db: np.ndarray

    @property
    def msd(self) -> np.ndarray:
        """Mean squared distance along the segment: ``(da² + da·db + db²) / 3``."""
        return (self.da * self.da + self.da * self.db + self.db * self.db) / 3.0

    @property
    def indentation(self) -> np.ndarray:
        """Minimum unsigned distance of the two endpoints to the line."""
        return np.minimum(np.abs(self.da), np.abs(self.db))

    @property
    def mid(self) -> np.ndarray:
        """Signed distance of the midpoint."""
        return 0.5 * (self.da + self.db)


@dataclass
class LabelView:
    """Instance + labels + derived Wall objects. Build with :meth:`create` or :meth:`changed`."""

    inst: HallwayInstance
    labels: np.ndarray
    walls: WallStats
    lines: np.ndarray
    has_wall: np.ndarray
    _angles: dict = field(default_factory=dict, repr=False)

    @classmethod
    def create(cls, inst: HallwayInstance, labels: np.ndarray) -> LabelView:
        """Full computation of the Wall objects from ``labels``."""
        labels = np.asarray(labels, dtype=np.int64)
        walls = WallStats.from_labels(inst, labels)
        lines, has = walls.lines(inst)
        return cls(inst, labels, walls, lines, has)

    def changed(self, k: int, new: int) -> LabelView:
        """The view with ``y_k = new``; Wall statistics updated in O(1)."""
        old = int(self.labels[k])
        labels = self.labels.copy()
        labels[k] = new
        walls = self.walls.changed(self.inst, k, old, new)
        if walls is self.walls:
            return LabelView(self.inst, labels, walls, self.lines, self.has_wall)
        lines, has = walls.lines(self.inst)
        return LabelView(self.inst, labels, walls, lines, has)

    def scope(self, k: int) -> np.ndarray:
        """Segments whose wall-dependent features can change with ``y_k``: k's side, or k."""
        s = int(self.inst.side[k])
        return self.inst.members(s) if s >= 0 else np.array([k], dtype=np.int64)

    def geometry(self, idx: np.ndarray) -> SideGeometry:
        """Distances of segments ``idx`` to their own side's Wall line."""
        idx = np.asarray(idx, dtype=np.int64)
        side = self.inst.side[idx]
        has = (side >= 0) & self.has_wall[np.maximum(side, 0)]
        line = self.lines[np.maximum(side, 0)]
        a, b = self.inst.a[idx], self.inst.b[idx]
        da = np.where(has, a[:, 0] * line[:, 0] + a[:, 1] * line[:, 1] - line[:, 2], 0.0)
        db = np.where(has, b[:, 0] * line[:, 0] + b[:, 1] * line[:, 1] - line[:, 2], 0.0)
        return SideGeometry(idx, has, da, db)

    def angle_parts(self, idx: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``|sin|`` and ``|cos|`` of the angle between each segment and its side's Wall line
        (as ``|d·n|``, ``|d×n|`` of unit vectors) and the "has a Wall line" mask."""
        idx = np.asarray(idx, dtype=np.int64)
        side = self.inst.side[idx]
        has = (side >= 0) & self.has_wall[np.maximum(side, 0)]
        line = self.lines[np.maximum(side, 0)]
        d = self.inst.dirs[idx]
        normal_part = np.abs(d[:, 0] * line[:, 0] + d[:, 1] * line[:, 1])
        along_part = np.abs(d[:, 0] * line[:, 1] - d[:, 1] * line[:, 0])
        return normal_part, along_part, has

    def angles(self, idx: np.ndarray) -> np.ndarray:
        """Angle (rad, [0, pi/2]) between each segment and its side's Wall line (0 if none)."""
        normal_part, along_part, has = self.angle_parts(idx)
        return np.where(has, np.arctan2(normal_part, along_part), 0.0)


def angle_thresholds(lo: float, width: float, bins: int) -> tuple[np.ndarray, np.ndarray]:
    """cos and sin of the inner bin edges ``lo + j·width``, j = 1 .. bins-1.

    The angle bin of a segment is the number of edges it reaches, ``Σ_j [|sin|·cos_j >=
    |cos|·sin_j]``: equal to ``floor((θ - lo) / width)`` clamped to the bins, without atan2.
    """
    edges = lo + width * np.arange(1, bins)
    return np.cos(edges), np.sin(edges)


def angle_bins(normal_part: np.ndarray, along_part: np.ndarray, cos_e: np.ndarray,
               sin_e: np.ndarray) -> np.ndarray:
    """Vectorised angle bins (see :func:`angle_thresholds`)."""
    reached = normal_part[:, None] * cos_e[None, :] >= along_part[:, None] * sin_e[None, :]
    return reached.sum(axis=1).astype(np.int64)
