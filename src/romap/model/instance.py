"""The unrolled RO-Map of one hallway: segment geometry, sides, neighbour pairs, moments.

A :class:`HallwayInstance` holds everything about a hallway that does not depend on the labels,
so that features and the sampler only read arrays. Coordinates are in the hallway's frame
(axis along x, left side at y > 0), shifted to the hallway's mean midpoint, which keeps the
Wall-line sufficient statistics well conditioned.

A hallway whose segments all have ``NO_SIDE`` gets its sides from its frame (given or
estimated); otherwise the map's sides are used as they are, and segments with ``NO_SIDE`` have no
Wall object. Segments aggregate into Wall objects by *group* (:mod:`romap.model.wall_groups`):
the map's ``wall_groups`` when given, else the sides, cut into runs of bounded extent. Segments
that belong to no hallway (``NO_HALLWAY``) are grouped into one extra
instance whose segments have no side: they get local and neighbourhood features only (plus the
"no wall" indicator), never Wall-object features.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from romap.hallways.frames import estimate_frame, sides_in_frame
from romap.model.point_pairs import close_pairs
from romap.model.recess import RecessGeometry, recess_geometry
from romap.model.wall_groups import wall_groups
from romap.segment_map import LEFT, NO_HALLWAY, NO_SIDE, RIGHT, SegmentMap

#: Two segments are neighbours when an endpoint of one is within this distance of an endpoint
#: of the other (metres, the paper's 40 cm).
NEIGHBOUR_RADIUS = 0.4
#: Side index of a segment with no side (hallway sides are 0 = LEFT, 1 = RIGHT).
NO_SIDE_INDEX = -1


@dataclass(frozen=True)
class HallwayInstance:
    """Label-independent arrays of one hallway (n segments).

    Attributes:
        hallway: hallway id in the source map (``NO_HALLWAY`` for the group of loose segments).
        index: (n,) positions of these segments in the source map.
        a, b: (n, 2) endpoints, metres, shifted by ``offset``.
        offset: (2,) shift subtracted from the map coordinates.
        lengths, log_lengths: (n,) segment lengths (m) and their natural logs.
        dirs: (n, 2) unit directions; phi: (n,) their angles ``atan2(dy, dx)``.
        rotation: (2, 2) rows = hallway axis and normal: instance coordinates are
            ``rotation @ (p - offset)``, so sides are ``v > 0`` / ``v < 0`` and walls are
            nearly horizontal (well-conditioned line statistics).
        side: (n,) int64 side index, 0 = LEFT, 1 = RIGHT, -1 = no side.
        group: (n,) int64 Wall-object group, 0..G-1, or -1 (no Wall object).
        outward: (G, 2) unit normal pointing away from the unit's centre for each group.
        moments: (n, 6) per-segment integrals along the segment ``[L, ∫x, ∫y, ∫xx, ∫xy, ∫yy]``.
        pairs: (P, 2) neighbour pairs i < j.
        nbr_ptr, nbr_idx: CSR neighbour lists (each pair appears in both lists).
        group_ptr, group_members: CSR lists of each group's segments.
        recess: recess ends and jamb pairs (:mod:`romap.model.recess`).
    """

    hallway: int
    index: np.ndarray
    a: np.ndarray
    b: np.ndarray
    offset: np.ndarray
    lengths: np.ndarray
    log_lengths: np.ndarray
    dirs: np.ndarray
    phi: np.ndarray
    rotation: np.ndarray
    side: np.ndarray
    group: np.ndarray
    outward: np.ndarray
    moments: np.ndarray
    pairs: np.ndarray
    nbr_ptr: np.ndarray
    nbr_idx: np.ndarray
    group_ptr: np.ndarray
    group_members: np.ndarray
    recess: RecessGeometry

    @property
    def n(self) -> int:
        """Number of segments."""
        return len(self.index)

    @property
    def n_groups(self) -> int:
        """Number of Wall-object groups."""
        return len(self.outward)

    def members(self, g: int) -> np.ndarray:
        """Segments of Wall-object group ``g``."""
        return self.group_members[self.group_ptr[g] : self.group_ptr[g + 1]]

    def neighbours(self, k: int) -> np.ndarray:
        """Neighbours of segment ``k``."""
        return self.nbr_idx[self.nbr_ptr[k] : self.nbr_ptr[k + 1]]


def segment_moments(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Exact integrals ``[L, ∫x, ∫y, ∫xx, ∫xy, ∫yy]`` along segments from ``a`` to ``b``.

    For ``p(t) = a + t (b - a)``, ``∫ p dl = L (a + b) / 2`` and
    ``∫ p p^T dl = L (a a^T + b b^T) / 3 + L (a b^T + b a^T) / 6``.
    """
    length = np.hypot(*(b - a).T)
    ax, ay, bx, by = a[:, 0], a[:, 1], b[:, 0], b[:, 1]
    return np.stack(
        [
            length,
            length * (ax + bx) / 2,
            length * (ay + by) / 2,
            length * (ax * ax + bx * bx) / 3 + length * (ax * bx) / 3,
            length * (ax * ay + bx * by) / 3 + length * (ax * by + bx * ay) / 6,
            length * (ay * ay + by * by) / 3 + length * (ay * by) / 3,
        ],
        axis=1,
    )


def neighbour_pairs(a: np.ndarray, b: np.ndarray, radius: float = NEIGHBOUR_RADIUS) -> np.ndarray:
    """(P, 2) pairs i < j of segments with some endpoint of i within ``radius`` of one of j."""
    n = len(a)
    if n < 2:
        return np.zeros((0, 2), dtype=np.int64)
    points = np.concatenate([a, b])
    raw = close_pairs(points, radius)
    seg = raw % n
    seg = seg[seg[:, 0] != seg[:, 1]]
    seg = np.sort(seg, axis=1)
    if len(seg) == 0:
        return np.zeros((0, 2), dtype=np.int64)
    return np.unique(seg, axis=0).astype(np.int64)


def _csr(n: int, pairs: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    src = np.concatenate([pairs[:, 0], pairs[:, 1]])
    dst = np.concatenate([pairs[:, 1], pairs[:, 0]])
    order = np.lexsort((dst, src))
    counts = np.bincount(src, minlength=n)
    ptr = np.concatenate([[0], np.cumsum(counts)]).astype(np.int64)
    return ptr, dst[order].astype(np.int64)


def build_instance(seg_map: SegmentMap, index: np.ndarray, hallway: int) -> HallwayInstance:
    """The instance of the segments ``index`` of ``seg_map`` forming hallway ``hallway``."""
    index = np.asarray(index, dtype=np.int64)
    starts, ends = seg_map.starts[index], seg_map.ends[index]
    n = len(index)
    offset = (0.5 * (starts + ends)).mean(axis=0) if n else np.zeros(2)
    side = np.full(n, NO_SIDE_INDEX, dtype=np.int64)
    rotation = np.eye(2)
    if hallway != NO_HALLWAY and n:
        raw = seg_map.sides[index]
        side[raw == LEFT] = 0
        side[raw == RIGHT] = 1
        frame = seg_map.frames.get(hallway) or estimate_frame(starts, ends)
        rotation = np.array([frame.axis, frame.normal], dtype=float)
        if np.all(raw == NO_SIDE):  # the map gives no sides for this hallway: use the frame
            side = np.where(sides_in_frame(frame, starts, ends) == LEFT, 0, 1).astype(np.int64)
    a, b = (starts - offset) @ rotation.T, (ends - offset) @ rotation.T
    vec = b - a
    lengths = np.hypot(vec[:, 0], vec[:, 1])
    dirs = vec / np.maximum(lengths, 1e-300)[:, None]
    pairs = neighbour_pairs(a, b)
    nbr_ptr, nbr_idx = _csr(n, pairs)
    raw = None if seg_map.wall_groups is None or hallway == NO_HALLWAY else (
        seg_map.wall_groups[index])
    groups = wall_groups(a, b, side, raw)
    recess = recess_geometry(a, b, dirs=dirs, lengths=lengths, group=groups.group,
                             outward=groups.outward, pairs=pairs, radius=NEIGHBOUR_RADIUS)
    return HallwayInstance(
        hallway=int(hallway), index=index, a=a, b=b, offset=offset, lengths=lengths,
        log_lengths=np.log(np.maximum(lengths, 1e-300)), dirs=dirs,
        phi=np.arctan2(dirs[:, 1], dirs[:, 0]), rotation=rotation, side=side,
        group=groups.group, outward=groups.outward, moments=segment_moments(a, b), pairs=pairs,
        nbr_ptr=nbr_ptr, nbr_idx=nbr_idx, group_ptr=groups.ptr, group_members=groups.members,
        recess=recess,
    )


def build_instances(seg_map: SegmentMap) -> list[HallwayInstance]:
    """One instance per hallway in hallway order, then one for ``NO_HALLWAY`` segments if any."""
    out = [build_instance(seg_map, np.flatnonzero(seg_map.hallways == h), h)
           for h in seg_map.hallway_ids]
    loose = np.flatnonzero(seg_map.hallways == NO_HALLWAY)
    if len(loose):
        out.append(build_instance(seg_map, loose, NO_HALLWAY))
    return out
