"""A corridor that bends: each straight piece of each wall is its own segment, never a chord.

Scans are ray-cast from a robot driving along the centre of a corridor 2 m wide whose second
10 m piece turns by 5-15 degrees; lines come from the real extractor.
"""

from __future__ import annotations

import numpy as np
import pytest

from romap.scans.extract import extract_lines
from romap.scans.fusion import FusionParams, fuse_lines
from tests.scans.raycast import scan_log

PIECE = 10.0
HALF = 1.0


def bent_corridor(bend_deg: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(walls (4, 4) right A, right B, left A, left B; robot poses; the corner's x)."""
    turn = np.deg2rad(bend_deg)
    u = np.array([np.cos(turn), np.sin(turn)])
    n = np.array([-u[1], u[0]])
    walls = []
    for side in (-1.0, 1.0):
        # The wall's corner lies on the bisector of the two normals (mitred corner).
        corner = np.array([PIECE, 0.0]) + side * HALF * (np.array([0.0, 1.0]) + n) / (
            1.0 + np.cos(turn))
        walls.append(np.r_[[0.0, side * HALF], corner])
        walls.append(np.r_[corner, corner + PIECE * u])
    walls = np.array([walls[0], walls[1], walls[2], walls[3]])
    along = np.arange(0.5, 2 * PIECE - 0.5, 0.25)
    centre = np.where(along[:, None] <= PIECE, np.c_[along, np.zeros_like(along)],
                      np.array([PIECE, 0.0]) + (along[:, None] - PIECE) * u)
    heading = np.where(along <= PIECE, 0.0, turn)
    return walls, np.c_[centre, heading], np.array([PIECE])


def segments_on(seg_map, wall: np.ndarray, tol: float = 0.1) -> np.ndarray:
    """Indices of segments lying along ``wall`` (both ends within ``tol`` of its line, their
    middle within its extent)."""
    a, b = wall[:2], wall[2:]
    d = (b - a) / np.linalg.norm(b - a)
    hits = []
    for k, (s, e) in enumerate(zip(seg_map.starts, seg_map.ends, strict=True)):
        off = [abs(d[0] * (p - a)[1] - d[1] * (p - a)[0]) for p in (s, e)]
        t = np.dot(0.5 * (s + e) - a, d)
        if max(off) <= tol and 0.0 <= t <= np.linalg.norm(b - a):
            hits.append(k)
    return np.array(hits, int)


def fused(bend_deg: float, params: FusionParams | None = None, seed: int = 3):
    walls, poses, _ = bent_corridor(bend_deg)
    log = scan_log(walls, poses, fov=np.pi, n_beams=361, noise=0.01, seed=seed)
    return walls, fuse_lines(extract_lines(log), params)


@pytest.mark.parametrize("bend_deg", [5.0, 8.0, 12.0, 15.0])
def test_each_side_of_a_bend_is_its_own_segment(bend_deg: float) -> None:
    walls, seg_map = fused(bend_deg)
    lengths = np.hypot(*(seg_map.ends - seg_map.starts).T)
    for wall in walls:
        on = segments_on(seg_map, wall)
        assert len(on) >= 1, f"no segment along {wall}"
        longest = on[np.argmax(lengths[on])]
        # The piece's own segment covers most of it and stays on its line.
        assert lengths[longest] >= 0.6 * PIECE
    # No segment runs as a chord across the corner: each lies along one piece.
    long = np.flatnonzero(lengths > 2.0)
    for k in long:
        assert any(k in segments_on(seg_map, wall, tol=0.06) for wall in walls), (
            f"segment {seg_map.starts[k]} -> {seg_map.ends[k]} follows no piece")


def test_without_the_straightness_test_the_bend_becomes_a_chord() -> None:
    """The check above can fail: merging freely joins the pieces across the corner."""
    _, seg_map = fused(8.0, FusionParams(straight_tolerance=np.inf))
    lengths = np.hypot(*(seg_map.ends - seg_map.starts).T)
    assert lengths.max() > 1.2 * PIECE


@pytest.mark.parametrize("seed", [0, 1])
def test_straight_noisy_wall_stays_one_segment(seed: int) -> None:
    walls, poses, _ = bent_corridor(0.0)
    log = scan_log(walls, poses, fov=np.pi, n_beams=361, noise=0.02, seed=seed)
    seg_map = fuse_lines(extract_lines(log))
    lengths = np.hypot(*(seg_map.ends - seg_map.starts).T)
    for side in (walls[0], walls[2]):
        whole = np.r_[side[:2], side[0] + 2 * PIECE, side[1]]
        on = segments_on(seg_map, whole)
        assert lengths[on].max() >= 0.9 * 2 * PIECE
