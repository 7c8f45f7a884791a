"""The core data type: a map of 2-D line segments, optionally grouped into hallways and labelled.

Everything is held as numpy arrays of length N so that geometry is vectorised. Coordinates are
metres in the map frame (REP-103). Labels are ``int8`` arrays holding :class:`~romap.labels.Label`
values or :data:`~romap.labels.UNLABELLED`.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field, replace

import numpy as np

from romap.labels import N_LABELS, UNLABELLED

#: Hallway index of a segment that belongs to no hallway.
NO_HALLWAY = -1
#: Side codes: left of the hallway axis (positive perpendicular offset), right, or unknown.
LEFT, RIGHT, NO_SIDE = 1, -1, 0
#: Region index of a segment in no region, and wall group of a segment in no explicit group.
NO_REGION = -1
NO_WALL_GROUP = -1
#: How a segment's labels were inferred (``SegmentMap.inference`` codes; map.json names them).
INFERENCE_METHODS = ("exact", "sampled", "unconverged")
NO_INFERENCE = -1
#: Kinds of region (see :class:`Region`).
REGION_KINDS = ("hallway", "room", "hall")


@dataclass(frozen=True)
class Region:
    """A part of the building: a hallway, a room or a hall, with its outline and wall lines.

    Attributes:
        id: region index, as used in :attr:`SegmentMap.regions`.
        kind: one of :data:`REGION_KINDS`.
        outline: (K, 2) polygon in metres, counter-clockwise, not closed (first != last).
        wall_lines: dominant wall lines of the region, each ``((x1, y1), (x2, y2))`` in metres;
            segments of wall group ``g`` of this region aggregate along ``wall_lines[g]``.
        hallway: the hallway index (into :attr:`SegmentMap.frames`) when ``kind == "hallway"``,
            else ``NO_HALLWAY``.
    """

    id: int
    kind: str
    outline: np.ndarray
    wall_lines: tuple[tuple[tuple[float, float], tuple[float, float]], ...] = ()
    hallway: int = -1


@dataclass(frozen=True)
class HallwayFrame:
    """A hallway's own frame: a point on its centre line, the unit axis direction, its width.

    Coordinates in the frame are ``u`` along ``axis`` and ``v`` to its left; segments with
    ``v > 0`` lie on the LEFT side.
    """

    origin: tuple[float, float]
    axis: tuple[float, float]
    width: float

    @property
    def normal(self) -> tuple[float, float]:
        """Unit vector to the left of the axis."""
        return (-self.axis[1], self.axis[0])

    def to_frame(self, points: np.ndarray) -> np.ndarray:
        """Map points (..., 2) in the map frame to (u, v) hallway coordinates."""
        d = np.asarray(points, dtype=float) - np.asarray(self.origin)
        ax = np.asarray(self.axis)
        nr = np.asarray(self.normal)
        return np.stack([d @ ax, d @ nr], axis=-1)


@dataclass
class SegmentMap:
    """N line segments with ids, hallway membership, sides, labels and metadata.

    Attributes:
        starts, ends: (N, 2) float arrays of endpoints in metres.
        ids: segment identifiers, unique, kept exactly as read.
        hallways: (N,) int array, hallway index or ``NO_HALLWAY``.
        sides: (N,) int8 array, ``LEFT``, ``RIGHT`` or ``NO_SIDE``.
        true_labels: (N,) int8 ground truth labels or ``UNLABELLED``.
        labels: (N,) int8 predicted labels or ``UNLABELLED``.
        marginals: (N, 3) float array of predicted label probabilities, or None.
        frames: hallway index -> :class:`HallwayFrame`.
        support: optional (N,) int array, laser points supporting each segment (from fusion).
        regions: optional (N,) int array, region index (key of ``region_table``) or
            ``NO_REGION``; None when regions were never computed.
        region_table: region index -> :class:`Region`.
        wall_groups: optional (N,) int array: the Wall-object group a segment aggregates into
            within its labelling unit (``hallways``), or ``NO_WALL_GROUP``. None means the
            groups follow ``sides`` (one Wall object per hallway side, the paper's model).
        scan_support: optional (N,) int array, number of scans supporting each segment.
        inference: optional (N,) int8 array: how the segment's unit was labelled, an index into
            :data:`INFERENCE_METHODS` (exact enumeration, sampled to convergence, sampling cap
            reached) or ``NO_INFERENCE``; None when the labeller does not say.
        units, frame, source: metadata written with the map.
    """

    starts: np.ndarray
    ends: np.ndarray
    ids: list[str]
    hallways: np.ndarray
    sides: np.ndarray
    true_labels: np.ndarray
    labels: np.ndarray
    marginals: np.ndarray | None = None
    frames: dict[int, HallwayFrame] = field(default_factory=dict)
    support: np.ndarray | None = None
    scan_support: np.ndarray | None = None
    regions: np.ndarray | None = None
    region_table: dict[int, Region] = field(default_factory=dict)
    wall_groups: np.ndarray | None = None
    inference: np.ndarray | None = None
    units: str = "m"
    frame: str = "map"
    source: str = ""

    def __post_init__(self) -> None:
        self.starts = np.asarray(self.starts, dtype=float).reshape(-1, 2)
        self.ends = np.asarray(self.ends, dtype=float).reshape(-1, 2)
        n = len(self.starts)
        self.ids = [str(i) for i in self.ids]
        self.hallways = np.asarray(self.hallways, dtype=np.int64).reshape(n)
        self.sides = np.asarray(self.sides, dtype=np.int8).reshape(n)
        self.true_labels = np.asarray(self.true_labels, dtype=np.int8).reshape(n)
        self.labels = np.asarray(self.labels, dtype=np.int8).reshape(n)
        if self.marginals is not None:
            self.marginals = np.asarray(self.marginals, dtype=float).reshape(n, N_LABELS)
        if self.support is not None:
            self.support = np.asarray(self.support, dtype=np.int64).reshape(n)
        if self.scan_support is not None:
            self.scan_support = np.asarray(self.scan_support, dtype=np.int64).reshape(n)
        if self.regions is not None:
            self.regions = np.asarray(self.regions, dtype=np.int64).reshape(n)
        if self.wall_groups is not None:
            self.wall_groups = np.asarray(self.wall_groups, dtype=np.int64).reshape(n)
        if self.inference is not None:
            self.inference = np.asarray(self.inference, dtype=np.int8).reshape(n)
        if len(self.ends) != n or len(self.ids) != n:
            msg = f"inconsistent sizes: {n} starts, {len(self.ends)} ends, {len(self.ids)} ids"
            raise ValueError(msg)

    @classmethod
    def from_arrays(
        cls,
        starts: np.ndarray | Sequence[Sequence[float]],
        ends: np.ndarray | Sequence[Sequence[float]],
        *,
        ids: Sequence[str] | None = None,
        hallways: np.ndarray | Sequence[int] | None = None,
        sides: np.ndarray | Sequence[int] | None = None,
        true_labels: np.ndarray | Sequence[int] | None = None,
        **metadata: object,
    ) -> SegmentMap:
        """Build a map from endpoints, defaulting everything not given."""
        n = len(np.asarray(starts).reshape(-1, 2))

        def _or(value: object, fill: int) -> np.ndarray:
            return np.full(n, fill) if value is None else np.asarray(value)

        return cls(
            starts=np.asarray(starts, dtype=float),
            ends=np.asarray(ends, dtype=float),
            ids=list(ids) if ids is not None else [str(i) for i in range(n)],
            hallways=_or(hallways, 0),
            sides=_or(sides, NO_SIDE),
            true_labels=_or(true_labels, UNLABELLED),
            labels=np.full(n, UNLABELLED),
            **metadata,  # type: ignore[arg-type]
        )

    def __len__(self) -> int:
        return len(self.starts)

    # ----- derived geometry -------------------------------------------------------------
    @property
    def vectors(self) -> np.ndarray:
        """(N, 2) end minus start."""
        return self.ends - self.starts

    @property
    def lengths(self) -> np.ndarray:
        """(N,) segment lengths in metres."""
        return np.hypot(*self.vectors.T)

    @property
    def directions(self) -> np.ndarray:
        """(N, 2) unit direction vectors (zero for zero-length segments)."""
        lengths = self.lengths
        with np.errstate(invalid="ignore", divide="ignore"):
            d = self.vectors / lengths[:, None]
        return np.nan_to_num(d)

    @property
    def angles(self) -> np.ndarray:
        """(N,) orientation in radians, in [-pi, pi]."""
        v = self.vectors
        return np.arctan2(v[:, 1], v[:, 0])

    @property
    def midpoints(self) -> np.ndarray:
        """(N, 2) segment midpoints."""
        return 0.5 * (self.starts + self.ends)

    @property
    def hallway_ids(self) -> list[int]:
        """Sorted hallway indices present (``NO_HALLWAY`` excluded)."""
        return sorted(int(h) for h in np.unique(self.hallways) if h != NO_HALLWAY)

    @property
    def has_truth(self) -> bool:
        """True when every segment has a true label."""
        return bool(len(self)) and bool(np.all(self.true_labels >= 0))

    # ----- selection --------------------------------------------------------------------
    def subset(self, index: np.ndarray | Sequence[int]) -> SegmentMap:
        """A new map with the segments selected by a boolean mask or index array."""
        idx = np.asarray(index)
        if idx.dtype == bool:
            idx = np.flatnonzero(idx)
        kept_hallways = {int(h) for h in self.hallways[idx]}
        return replace(
            self,
            starts=self.starts[idx],
            ends=self.ends[idx],
            ids=[self.ids[i] for i in idx],
            hallways=self.hallways[idx],
            sides=self.sides[idx],
            true_labels=self.true_labels[idx],
            labels=self.labels[idx],
            marginals=None if self.marginals is None else self.marginals[idx],
            support=None if self.support is None else self.support[idx],
            scan_support=None if self.scan_support is None else self.scan_support[idx],
            regions=None if self.regions is None else self.regions[idx],
            wall_groups=None if self.wall_groups is None else self.wall_groups[idx],
            inference=None if self.inference is None else self.inference[idx],
            frames={h: f for h, f in self.frames.items() if h in kept_hallways},
        )

    def hallway(self, h: int) -> SegmentMap:
        """The segments of hallway ``h``."""
        return self.subset(self.hallways == h)

    def split_hallways(self) -> list[SegmentMap]:
        """One map per hallway, in hallway order."""
        return [self.hallway(h) for h in self.hallway_ids]

    def copy(self) -> SegmentMap:
        """A deep copy (arrays copied)."""
        return self.subset(np.arange(len(self)))
