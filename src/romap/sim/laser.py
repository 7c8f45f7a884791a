"""A 2-D laser scanner ray-cast against a world's surfaces, with the noise of a real log.

The scanner casts ``beams`` rays spread evenly over ``fov_deg`` (both ends included, so 181 or
361 beams over 180 degrees give CARMEN's 1 or 0.5 degree FLASER layout), centred on the heading.
Each ray returns the distance to the nearest surface it crosses, plus Gaussian range noise;
rays that hit nothing within ``max_range``, hit a surface at a grazing incidence or drop out at
random return nothing (NaN in the :class:`~romap.scan_log.ScanLog`). Ranges are measured from the
*true* pose while the log records the pose plus a slowly drifting error, like a SLAM-corrected
log whose scans are aligned to a few centimetres.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields

import numpy as np

from romap.errors import RomapError
from romap.scan_log import ScanLog
from romap.sim.world import Surfaces, World

#: Surface index recorded for a beam that hit nothing (or was dropped before hitting).
NO_HIT = -1
#: Limits that keep one simulation bounded in time and memory: beams per scan, the smallest
#: distance between scans (metres) and the most scans along one trajectory (500 m every 1 cm).
MAX_BEAMS = 3600
MIN_SCAN_SPACING = 0.01
MAX_SCANS = 50_000


@dataclass(frozen=True)
class Scanner:
    """Scanner and log-noise parameters (defaults: a SICK LMS in a SLAM-corrected log).

    The pose-noise defaults were calibrated on the shared corrected Radish logs: the RMS scatter
    of all scan points about the long fused lines of ``extract_map`` is 1.3 cm (Seattle), 2.0 cm
    (CSAIL), 2.8 cm (ACES), 3.3 cm (Intel); simulated office hallways with these defaults give
    1.2-1.9 cm (0.7 cm without pose noise, 1.4-3.4 cm with 2 cm / 0.3 degrees).

    Attributes:
        beams: rays per scan (361).
        fov_deg: field of view in degrees, centred on the heading (180).
        max_range: metres; farther surfaces give no return (81.92, the SICK's no-return value).
        range_sigma: standard deviation of range noise, metres (0.01).
        dropout: probability that a beam returns nothing at random (0.002).
        max_incidence_deg: beams hitting a surface more obliquely than this return nothing (86).
        scan_spacing: metres travelled between scans (0.25).
        pose_sigma: standard deviation of the residual pose error in x and y, metres (0.015).
        heading_sigma_deg: standard deviation of the residual heading error, degrees (0.15).
        pose_correlation: distance over which the pose error changes, metres (3).
    """

    beams: int = 361
    fov_deg: float = 180.0
    max_range: float = 81.92
    range_sigma: float = 0.01
    dropout: float = 0.002
    max_incidence_deg: float = 86.0
    scan_spacing: float = 0.25
    pose_sigma: float = 0.015
    heading_sigma_deg: float = 0.15
    pose_correlation: float = 3.0

    def __post_init__(self) -> None:
        for f in fields(self):
            value = getattr(self, f.name)
            if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(
                    value):
                raise RomapError(f"scanner: {f.name} must be a finite number, got {value!r}")
        checks = [("beams", self.beams == int(self.beams) and 2 <= self.beams <= MAX_BEAMS,
                   f"a whole number from 2 to {MAX_BEAMS}"),
                  ("fov_deg", 0 < self.fov_deg <= 360, "in (0, 360]"),
                  ("max_range", self.max_range > 0, "positive"),
                  ("range_sigma", self.range_sigma >= 0, "at least 0"),
                  ("dropout", 0 <= self.dropout < 1, "in [0, 1)"),
                  ("max_incidence_deg", 0 < self.max_incidence_deg <= 90, "in (0, 90]"),
                  ("scan_spacing", self.scan_spacing >= MIN_SCAN_SPACING,
                   f"at least {MIN_SCAN_SPACING} m"),
                  ("pose_sigma", self.pose_sigma >= 0, "at least 0"),
                  ("heading_sigma_deg", self.heading_sigma_deg >= 0, "at least 0"),
                  ("pose_correlation", self.pose_correlation > 0, "positive")]
        for name, ok, expected in checks:
            if not ok:
                raise RomapError(f"scanner: {name} must be {expected}, got {getattr(self, name)!r}")

    @property
    def angles(self) -> np.ndarray:
        """(B,) beam angles relative to the heading, radians, first beam at -fov/2."""
        half = np.deg2rad(self.fov_deg) / 2
        if self.fov_deg == 360:  # do not cast the same ray twice
            return np.linspace(-half, half, self.beams, endpoint=False)
        return np.linspace(-half, half, self.beams)


@dataclass
class SimulatedLog:
    """The output of :func:`simulate_scans`: the log as a reader would return it, plus truth.

    ``hits`` (S, B) holds the index into ``surfaces`` of the surface each beam hit, or
    :data:`NO_HIT`; it is set also for beams whose return was dropped (``ranges`` NaN) so that
    ``hits.ravel()[ok]`` with ``ok = isfinite(log.beam_ranges)`` are the hits seen in the log.
    """

    log: ScanLog
    true_poses: np.ndarray
    hits: np.ndarray
    surfaces: Surfaces


def cast_rays(origins: np.ndarray, directions: np.ndarray, surfaces: Surfaces,
              max_range: float = np.inf) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Exact distances along rays to the nearest surface.

    Args:
        origins: (R, 2) ray origins, metres.
        directions: (R, 2) unit ray directions.
        surfaces: the surfaces to hit.
        max_range: hits farther than this count as none (metres).
    Returns:
        ``(distance, index, cos_incidence)``, each (R,): NaN / :data:`NO_HIT` / NaN where the
        ray hits nothing. A ray grazing along a surface (parallel) does not hit it.
    """
    o = np.asarray(origins, float).reshape(-1, 2)
    d = np.asarray(directions, float).reshape(-1, 2)
    r = len(o)
    if len(surfaces) == 0 or r == 0:
        return np.full(r, np.nan), np.full(r, NO_HIT), np.full(r, np.nan)
    p, e = surfaces.starts, surfaces.ends - surfaces.starts  # (M, 2)
    dist = np.full(r, np.inf)
    index = np.full(r, NO_HIT, dtype=np.int64)
    chunk = max(1, 2_000_000 // max(len(p), 1))
    for lo in range(0, r, chunk):
        oo, dd = o[lo:lo + chunk, None, :], d[lo:lo + chunk, None, :]
        w = p[None] - oo  # (C, M, 2)
        denom = dd[..., 0] * e[None, :, 1] - dd[..., 1] * e[None, :, 0]
        with np.errstate(divide="ignore", invalid="ignore"):
            t = (w[..., 0] * e[None, :, 1] - w[..., 1] * e[None, :, 0]) / denom
            s = (w[..., 0] * dd[..., 1] - w[..., 1] * dd[..., 0]) / denom
        ok = (denom != 0) & (t > 1e-9) & (s >= 0) & (s <= 1)
        t = np.where(ok, t, np.inf)
        k = np.argmin(t, axis=1)
        best = t[np.arange(len(k)), k]
        dist[lo:lo + chunk] = best
        index[lo:lo + chunk] = np.where(np.isfinite(best), k, NO_HIT)
    miss = ~np.isfinite(dist) | (dist > max_range)
    index[miss] = NO_HIT
    dist[miss] = np.nan
    lengths = surfaces.lengths
    hit = index >= 0
    normal = np.zeros((r, 2))
    k = index[hit]
    normal[hit] = np.stack([-e[k, 1], e[k, 0]], axis=1) / lengths[k, None]
    cos_inc = np.full(r, np.nan)
    cos_inc[hit] = np.abs(np.sum(normal[hit] * d[hit], axis=1))
    return dist, index, cos_inc


def scan_poses(world: World, spacing: float) -> np.ndarray:
    """(S, 4) ``t, x, y, theta`` sampled every ``spacing`` metres along the world's trajectory."""
    traj = world.trajectory
    if len(traj) < 2:
        raise RomapError("the world has no trajectory (need at least 2 poses) to take scans along")
    step = np.hypot(*np.diff(traj[:, 1:3], axis=0).T)
    travelled = np.concatenate([[0.0], np.cumsum(step)])
    if not travelled[-1] / spacing < MAX_SCANS:
        msg = (f"the trajectory is {travelled[-1]:.4g} m long: scans every {spacing:g} m would "
               f"be more than {MAX_SCANS}; use a shorter trajectory or a larger spacing")
        raise RomapError(msg)
    at = np.arange(0.0, travelled[-1] + 1e-9, spacing)
    cols = [np.interp(at, travelled, traj[:, k]) for k in range(3)]
    heading = np.unwrap(traj[:, 3])
    theta = np.angle(np.exp(1j * np.interp(at, travelled, heading)))
    return np.stack([*cols, theta], axis=1)


def _smooth_noise(rng: np.random.Generator, travelled: np.ndarray, sigma: float,
                  correlation: float) -> np.ndarray:
    """A stationary Gauss-Markov error sampled along ``travelled`` metres, std ``sigma``."""
    out = np.zeros(len(travelled))
    if sigma == 0 or len(out) == 0:
        return out
    out[0] = rng.normal(0, sigma)
    for k in range(1, len(out)):
        a = np.exp(-(travelled[k] - travelled[k - 1]) / correlation)
        out[k] = a * out[k - 1] + np.sqrt(1 - a * a) * rng.normal(0, sigma)
    return out


def simulate_scans(world: World, scanner: Scanner | None = None, seed: int = 0) -> SimulatedLog:
    """Take scans along the world's trajectory; returns the noisy log and the beam truth."""
    sc = scanner or Scanner()
    rng = np.random.default_rng(seed)
    surfaces = world.surfaces()
    poses = scan_poses(world, sc.scan_spacing)
    s, angles = len(poses), sc.angles
    th = poses[:, 3:4] + angles[None, :]
    dirs = np.stack([np.cos(th), np.sin(th)], axis=-1).reshape(-1, 2)
    origins = np.repeat(poses[:, 1:3], len(angles), axis=0)
    dist, index, cos_inc = cast_rays(origins, dirs, surfaces, sc.max_range)
    ranges = dist + rng.normal(0.0, sc.range_sigma, size=dist.shape)
    grazing = cos_inc < np.cos(np.deg2rad(sc.max_incidence_deg))
    lost = (rng.random(dist.shape) < sc.dropout) | grazing
    ranges[lost | (ranges <= 0) | (ranges >= sc.max_range)] = np.nan
    travelled = np.arange(s) * sc.scan_spacing
    noisy = poses[:, 1:].copy()
    noisy[:, 0] += _smooth_noise(rng, travelled, sc.pose_sigma, sc.pose_correlation)
    noisy[:, 1] += _smooth_noise(rng, travelled, sc.pose_sigma, sc.pose_correlation)
    noisy[:, 2] += _smooth_noise(rng, travelled, np.deg2rad(sc.heading_sigma_deg),
                                 sc.pose_correlation)
    noisy[:, 2] = np.angle(np.exp(1j * noisy[:, 2]))
    log = ScanLog.from_rows(
        times=poses[:, 0], laser_poses=noisy, robot_poses=noisy,
        ranges=ranges.reshape(s, -1), angles=np.tile(angles, (s, 1)),
        max_ranges=np.full(s, sc.max_range),
        odometry=np.column_stack([poses[:, 0], noisy]), source=f"simulated:{world.name}",
    )
    return SimulatedLog(log=log, true_poses=poses[:, 1:], hits=index.reshape(s, -1),
                        surfaces=surfaces)
