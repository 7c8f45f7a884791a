"""A labelling of one hallway with its Wall objects: what every template reads.

:class:`LabelView` bundles the instance, a label vector and the Wall statistics and lines that
follow from it, plus the per-segment geometry relative to the Wall line of the segment's group
(signed endpoint distances, indentation, angle), computed on demand for a subset of segments.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from romap.model.instance import HallwayInstance
from romap.model.walls import WallStats


@dataclass
class SideGeometry:
    """Geometry of segments ``idx`` relative to the Wall line of their own group.

    ``has`` is False for segments in no group or whose group has no Wall object; all other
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
        """Segments whose wall-dependent features can change with ``y_k``: k's group, or k."""
        s = int(self.inst.group[k])
        return self.inst.members(s) if s >= 0 else np.array([k], dtype=np.int64)

    def _own_line(self, idx: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Whether each segment's group has a Wall object, and that object's line rows."""
        group = self.inst.group[idx]
        if self.inst.n_groups == 0:
            return np.zeros(len(idx), dtype=bool), np.zeros((len(idx), 3))
        safe = np.maximum(group, 0)
        return (group >= 0) & self.has_wall[safe], self.lines[safe]

    def geometry(self, idx: np.ndarray) -> SideGeometry:
        """Distances of segments ``idx`` to their own group's Wall line."""
        idx = np.asarray(idx, dtype=np.int64)
        has, line = self._own_line(idx)
        a, b = self.inst.a[idx], self.inst.b[idx]
        da = np.where(has, a[:, 0] * line[:, 0] + a[:, 1] * line[:, 1] - line[:, 2], 0.0)
        db = np.where(has, b[:, 0] * line[:, 0] + b[:, 1] * line[:, 1] - line[:, 2], 0.0)
        return SideGeometry(idx, has, da, db)

    def angles(self, idx: np.ndarray) -> np.ndarray:
        """Angle (rad, [0, pi/2]) between each segment and its group's Wall line (0 if none)."""
        idx = np.asarray(idx, dtype=np.int64)
        has, line = self._own_line(idx)
        psi = np.arctan2(line[:, 0], -line[:, 1])
        return np.where(has, fold_angle(self.inst.phi[idx] - psi), 0.0)


def fold_angle(x: np.ndarray) -> np.ndarray:
    """Angle between two undirected lines from the difference of their directions: [0, pi/2].

    ``d = x mod pi``, then ``min(d, pi - d)``; written with the same operations as the kernel's
    scalar version so both give identical bits.
    """
    d = x - np.pi * np.floor(x * (1.0 / np.pi))
    return np.where(d > np.pi / 2, np.pi - d, d)
