"""Hallways of a building-scale segment map, from the trajectory's straight runs and the walls.

For every straight run of the robot (:mod:`romap.hallways.trajectory`) the segments near-parallel
to it (``wall_angle``) are collected on each side within ``max_width``; on each side the wall is
the ``wall_band``-wide offset window nearest to the path that holds parallel segments over at
least ``min_wall_coverage`` of the run's length. A run is a hallway only when both walls exist and
lie ``min_width`` to ``max_width`` apart. The hallway's axis is then refined to the
length-squared-weighted direction of the two walls, its centre line runs midway between them and
its width is their distance; its extent is the run's, grown along the axis while both walls go on
(gaps up to ``wall_gap``). Hallways found twice are joined (see :func:`_merge_duplicates`).
Segments inside the hallway's box (its extent plus ``end_margin``, its walls plus ``side_margin``
for door recesses) are assigned to it with their side; a segment in several boxes goes to the
hallway it is most parallel to. Segments in no box keep ``NO_HALLWAY``.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from romap.hallways.trajectory import StraightRun, TrajectoryParams, make_run, straight_runs
from romap.segment_map import LEFT, NO_HALLWAY, NO_SIDE, RIGHT, HallwayFrame, SegmentMap


@dataclass(frozen=True)
class HallwayParams:
    """Parameters of hallway detection (metres, radians, fractions).

    Attributes:
        wall_angle: segments within this angle of the run's axis may be wall (rad). Default 10°.
        min_width: walls closer than this are not a hallway (m). Default 1.0.
        max_width: walls farther apart than this are not a hallway; also the farthest a wall may
            be from the robot's path (m). Default 3.5.
        wall_band: width of the offset band taken as one wall (m). Default 0.3.
        min_wall_coverage: fraction of the run's length each wall must cover. Default 0.25.
        side_margin: how far behind a wall segments still belong to the hallway (door recesses)
            (m). Default 0.6.
        end_margin: how far beyond the hallway's ends along the axis segments belong (m).
            Default 1.0.
        wall_gap: a hallway extends beyond the robot's run as long as both walls continue,
            bridging gaps (open doors) up to this long (m). Default 2.0.
    """

    wall_angle: float = float(np.deg2rad(10.0))
    min_width: float = 1.0
    max_width: float = 3.5
    wall_band: float = 0.3
    min_wall_coverage: float = 0.25
    side_margin: float = 0.6
    end_margin: float = 1.0
    wall_gap: float = 2.0


@dataclass
class Hallway:
    """A detected hallway: its frame, its extent along the axis from the frame origin (m), and
    the straight run of the trajectory it was found from."""

    frame: HallwayFrame
    extent: tuple[float, float]
    run: StraightRun


def _nearest_wall(v: np.ndarray, weight: np.ndarray, band: float, need: float) -> float | None:
    """Centre of the ``band``-wide offset window nearest to 0 holding at least ``need`` weight."""
    if len(v) == 0:
        return None
    order = np.argsort(np.abs(v))
    v, weight = v[order], weight[order]
    # Windows [v_k, v_k + band] outward from the path: sorted by distance, so the first window
    # with enough weight is the nearest wall.
    dist = np.abs(v)
    cum = np.concatenate([[0.0], np.cumsum(weight)])
    hi = np.searchsorted(dist, dist + band, side="right")
    mass = cum[hi] - cum[np.arange(len(v))]
    ok = np.flatnonzero(mass >= need)
    if len(ok) == 0:
        return None
    k = int(ok[0])
    inside = slice(k, hi[k])
    return float(np.average(v[inside], weights=weight[inside]))


def _walls(seg_map: SegmentMap, centre: np.ndarray, axis: np.ndarray, extent: tuple[float, float],
           p: HallwayParams) -> tuple[np.ndarray, np.ndarray] | None:
    """Masks of the left and right wall segments of a run, or None when it is no hallway.

    On each side the wall is the nearest offset band holding parallel segments over at least
    ``min_wall_coverage`` of the run's length: the walls that bound the robot's path.
    """
    normal = np.array([-axis[1], axis[0]])
    cos_angle = np.abs(seg_map.directions @ axis)
    parallel = cos_angle >= np.cos(p.wall_angle)
    u0 = (seg_map.starts - centre) @ axis
    u1 = (seg_map.ends - centre) @ axis
    lo, hi = np.minimum(u0, u1), np.maximum(u0, u1)
    overlap = np.clip(np.minimum(hi, extent[1]) - np.maximum(lo, extent[0]), 0.0, None)
    v = (seg_map.midpoints - centre) @ normal
    near = parallel & (overlap > 0) & (np.abs(v) <= p.max_width)
    need = p.min_wall_coverage * (extent[1] - extent[0])
    masks = []
    for sign in (1.0, -1.0):
        side = near & (sign * v > 0.2)
        offset = _nearest_wall(v[side], overlap[side], p.wall_band, need)
        if offset is None:
            return None
        masks.append(side & (np.abs(v - offset) <= 0.5 * p.wall_band + 0.05))
    return masks[0], masks[1]


def _hallway_of_run(seg_map: SegmentMap, run: StraightRun, p: HallwayParams) -> Hallway | None:
    """The hallway along a straight run, or None when its walls do not make one."""
    walls = _walls(seg_map, run.centre, run.axis, run.extent, p)
    if walls is None:
        return None
    left, right = walls
    both = left | right
    weights = seg_map.lengths[both] ** 2
    doubled = 2.0 * np.arctan2(seg_map.vectors[both, 1], seg_map.vectors[both, 0])
    mean = np.sum(weights * np.exp(1j * doubled))
    axis = np.array([np.cos(0.5 * np.angle(mean)), np.sin(0.5 * np.angle(mean))])
    if axis @ run.axis < 0:
        axis = -axis
    normal = np.array([-axis[1], axis[0]])
    mids = seg_map.midpoints
    lengths = seg_map.lengths
    v_left = float(np.average((mids[left] - run.centre) @ normal, weights=lengths[left]))
    v_right = float(np.average((mids[right] - run.centre) @ normal, weights=lengths[right]))
    width = v_left - v_right
    if not p.min_width <= width <= p.max_width:
        return None
    origin = run.centre + 0.5 * (v_left + v_right) * normal
    u = (run.points - origin) @ axis
    frame = HallwayFrame(origin=(float(origin[0]), float(origin[1])),
                         axis=(float(axis[0]), float(axis[1])), width=float(width))
    extent = _grow_along_walls(seg_map, frame, (float(u.min()), float(u.max())), p)
    return Hallway(frame, extent, run)


def _reach(lo: np.ndarray, hi: np.ndarray, start: float, gap: float) -> float:
    """How far (increasing u) wall pieces [lo, hi] continue from ``start`` with gaps <= gap."""
    reach = start
    for k in np.argsort(lo):
        if lo[k] > reach + gap:
            break
        reach = max(reach, float(hi[k]))
    return reach


def _grow_along_walls(seg_map: SegmentMap, frame: HallwayFrame, extent: tuple[float, float],
                      p: HallwayParams) -> tuple[float, float]:
    """The run's extent grown along the axis as far as *both* walls continue (gaps up to
    ``wall_gap``), so a hallway covers the corridor beyond where the robot turned."""
    a = frame.to_frame(seg_map.starts)
    b = frame.to_frame(seg_map.ends)
    parallel = np.abs(seg_map.directions @ np.asarray(frame.axis)) >= np.cos(p.wall_angle)
    lo, hi = np.minimum(a[:, 0], b[:, 0]), np.maximum(a[:, 0], b[:, 0])
    v = 0.5 * (a[:, 1] + b[:, 1])
    half = 0.5 * frame.width
    grown = []
    for sign in (1.0, -1.0):  # growing to +u, then to -u (mirrored)
        reaches = []
        for side in (1.0, -1.0):
            wall = parallel & (np.abs(v - side * half) <= 0.5 * p.wall_band + 0.05)
            ulo, uhi = (lo[wall], hi[wall]) if sign > 0 else (-hi[wall], -lo[wall])
            start = extent[1] if sign > 0 else -extent[0]
            reaches.append(_reach(ulo, uhi, start, p.wall_gap))
        grown.append(min(reaches))
    return (-grown[1], grown[0])


def _membership(seg_map: SegmentMap, hallway: Hallway, p: HallwayParams) -> np.ndarray:
    """Mask of the segments inside a hallway's box."""
    frame = hallway.frame
    a = frame.to_frame(seg_map.starts)
    b = frame.to_frame(seg_map.ends)
    u_lo = hallway.extent[0] - p.end_margin
    u_hi = hallway.extent[1] + p.end_margin
    half = 0.5 * frame.width + p.side_margin
    du = b[:, 0] - a[:, 0]
    safe = np.where(np.abs(du) > 1e-12, du, 1.0)
    t0 = np.where(np.abs(du) > 1e-12, (u_lo - a[:, 0]) / safe, -np.inf)
    t1 = np.where(np.abs(du) > 1e-12, (u_hi - a[:, 0]) / safe, np.inf)
    t_in = np.clip(np.minimum(t0, t1), 0.0, 1.0)
    t_out = np.clip(np.maximum(t0, t1), 0.0, 1.0)
    inside_u = np.where(np.abs(du) > 1e-12, t_out > t_in,
                        (a[:, 0] >= u_lo) & (a[:, 0] <= u_hi))
    v_in = a[:, 1] + t_in * (b[:, 1] - a[:, 1])
    v_out = a[:, 1] + t_out * (b[:, 1] - a[:, 1])
    return inside_u & (np.abs(v_in) <= half) & (np.abs(v_out) <= half)


def _same_corridor(a: Hallway, b: Hallway, p: TrajectoryParams) -> bool:
    """Whether two hallways are parallel, share a centre line and touch along it."""
    axis_a, axis_b = np.asarray(a.frame.axis), np.asarray(b.frame.axis)
    if abs(float(axis_a @ axis_b)) < np.cos(p.join_angle):
        return False
    offset = np.asarray(b.frame.origin) - np.asarray(a.frame.origin)
    if abs(float(offset @ np.asarray(a.frame.normal))) > 0.5 * max(a.frame.width, b.frame.width):
        return False
    shift = float(offset @ axis_a)
    sign = 1.0 if axis_a @ axis_b > 0 else -1.0
    lo_b, hi_b = sorted((shift + sign * b.extent[0], shift + sign * b.extent[1]))
    gap = max(lo_b - a.extent[1], a.extent[0] - hi_b)
    return gap <= p.join_gap


def _overlap_fraction(a: Hallway, b: Hallway) -> float:
    """Fraction of ``b``'s extent lying within ``a``'s, along ``a``'s axis."""
    axis = np.asarray(a.frame.axis)
    u = (b.run.points - np.asarray(a.frame.origin)) @ axis
    return float(np.mean((u >= a.extent[0]) & (u <= a.extent[1])))


def _merge_duplicates(seg_map: SegmentMap, hallways: list[Hallway], p: HallwayParams,
                      tp: TrajectoryParams) -> list[Hallway]:
    """Join hallways found twice (runs the path's sideways wandering kept apart).

    Two hallways of one corridor are refitted as one when the joint fit keeps the longer one's
    width (within ``wall_band``); otherwise a shorter one lying mostly inside the longer one is
    dropped (a wider or narrower stretch of the same corridor), and partial overlaps stay apart.
    """
    hallways = sorted(hallways, key=lambda h: h.run.length, reverse=True)
    kept_apart: set[tuple[int, int]] = set()
    changed = True
    while changed:
        changed = False
        for i in range(len(hallways)):
            for j in range(i + 1, len(hallways)):
                a, b = hallways[i], hallways[j]
                if (id(a), id(b)) in kept_apart or not _same_corridor(a, b, tp):
                    continue
                points = np.concatenate([a.run.points, b.run.points])
                merged = _hallway_of_run(seg_map, make_run(points), p)
                if merged is not None and abs(merged.frame.width - a.frame.width) <= p.wall_band:
                    hallways[i] = merged
                elif _overlap_fraction(a, b) < 0.5:
                    kept_apart.add((id(a), id(b)))
                    continue
                del hallways[j]
                changed = True
                break
            if changed:
                break
    return sorted(hallways, key=lambda h: h.extent[1] - h.extent[0], reverse=True)


def detect_hallways(seg_map: SegmentMap, trajectory: np.ndarray,
                    params: HallwayParams | None = None,
                    trajectory_params: TrajectoryParams | None = None) -> list[Hallway]:
    """Hallways along the straight runs of ``trajectory`` (K, 2) whose walls are in the map,
    longest first."""
    p = params or HallwayParams()
    tp = trajectory_params or TrajectoryParams()
    found = []
    for run in straight_runs(trajectory, tp):
        hallway = _hallway_of_run(seg_map, run, p)
        if hallway is not None:
            found.append(hallway)
    return _merge_duplicates(seg_map, found, p, tp)


def assign_hallways(seg_map: SegmentMap, hallways: list[Hallway],
                    params: HallwayParams | None = None) -> SegmentMap:
    """A copy of the map with hallway index, side and frame set from ``hallways``."""
    p = params or HallwayParams()
    n = len(seg_map)
    best = np.full(n, NO_HALLWAY, dtype=np.int64)
    best_score = np.full(n, -np.inf)
    for h, hallway in enumerate(hallways):
        inside = _membership(seg_map, hallway, p)
        score = np.abs(seg_map.directions @ np.asarray(hallway.frame.axis))
        better = inside & (score > best_score + 1e-9)
        best[better] = h
        best_score[better] = score[better]
    sides = np.full(n, NO_SIDE, dtype=np.int8)
    frames = {}
    for h, hallway in enumerate(hallways):
        idx = np.flatnonzero(best == h)
        if len(idx) == 0:
            continue
        frames[h] = hallway.frame
        v = hallway.frame.to_frame(seg_map.midpoints[idx])[:, 1]
        sides[idx] = np.where(v >= 0.0, LEFT, RIGHT)
    # Renumber the hallways that kept segments 0..H-1 in detection order.
    used = sorted(frames)
    renumber = {old: new for new, old in enumerate(used)}
    hall = np.array([renumber.get(int(b), NO_HALLWAY) for b in best], dtype=np.int64)
    return replace(seg_map, hallways=hall, sides=sides,
                   frames={renumber[h]: frames[h] for h in used})
