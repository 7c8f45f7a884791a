"""Test helper: laser scans ray-cast from known wall lines into a :class:`ScanLog`."""

from __future__ import annotations

import numpy as np

from romap.scan_log import ScanLog


def cast(walls: np.ndarray, pose: tuple[float, float, float], angles: np.ndarray,
         max_range: float = 30.0) -> np.ndarray:
    """Ranges of beams at ``angles`` (relative to the pose heading) against segments (W, 4)."""
    walls = np.asarray(walls, float).reshape(-1, 4)
    x, y, th = pose
    d = np.stack([np.cos(th + angles), np.sin(th + angles)], axis=1)[:, None, :]  # (B,1,2)
    a = walls[None, :, :2]
    e = walls[None, :, 2:] - a  # (1,W,2)
    w = a - np.array([x, y])  # (1,W,2)
    denom = d[..., 0] * e[..., 1] - d[..., 1] * e[..., 0]
    with np.errstate(divide="ignore", invalid="ignore"):
        t = (w[..., 0] * e[..., 1] - w[..., 1] * e[..., 0]) / denom
        s = (w[..., 0] * d[..., 1] - w[..., 1] * d[..., 0]) / denom
    hit = (np.abs(denom) > 1e-12) & (t > 1e-9) & (s >= 0) & (s <= 1)
    t = np.where(hit, t, np.inf).min(axis=1)
    return np.where(t <= max_range, t, np.nan)


def scan_log(walls: np.ndarray, poses: np.ndarray, *, n_beams: int = 361,
             fov: float = np.pi, noise: float = 0.0, seed: int = 0,
             max_range: float = 30.0) -> ScanLog:
    """A log of scans from ``poses`` (S, 3); ``fov`` 2*pi gives 360-degree scans."""
    rng = np.random.default_rng(seed)
    poses = np.asarray(poses, float).reshape(-1, 3)
    if fov >= 2 * np.pi - 1e-9:
        angles = -np.pi + 2 * np.pi * np.arange(n_beams) / n_beams
    else:
        angles = -0.5 * fov + fov * np.arange(n_beams) / (n_beams - 1)
    ranges = np.array([cast(walls, tuple(p), angles, max_range) for p in poses])
    ranges = ranges + noise * rng.standard_normal(ranges.shape)
    s = len(poses)
    return ScanLog.from_rows(times=np.arange(s, dtype=float), laser_poses=poses,
                             robot_poses=poses, ranges=ranges, angles=np.tile(angles, (s, 1)),
                             max_ranges=np.full(s, max_range))


def corridor_walls(length: float = 20.0, width: float = 2.0, door_at: float = 8.0,
                   door_width: float = 0.9, recess: float = 0.1) -> np.ndarray:
    """A closed corridor along x (y from -width/2 to width/2) with one recessed door on the left."""
    h = 0.5 * width
    return np.array([
        [0.0, -h, length, -h],           # right wall
        [0.0, h, door_at, h],            # left wall before the door
        [door_at, h, door_at, h + recess],
        [door_at, h + recess, door_at + door_width, h + recess],  # the door, recessed
        [door_at + door_width, h + recess, door_at + door_width, h],
        [door_at + door_width, h, length, h],  # left wall after the door
        [0.0, -h, 0.0, h],                # end walls
        [length, -h, length, h],
    ])


def write_flaser(log: ScanLog, path, *, no_return: float = 81.91) -> None:
    """Write a 180-degree ScanLog as an old-format CARMEN log (FLASER lines, gzip if .gz)."""
    import gzip  # noqa: PLC0415
    from pathlib import Path  # noqa: PLC0415

    lines = ["# synthetic CARMEN log written by the romap tests"]
    for i in range(len(log)):
        r = np.where(np.isfinite(log.scan_ranges(i)), log.scan_ranges(i), no_return)
        x, y, th = log.laser_poses[i]
        values = " ".join(f"{v:.4f}" for v in r)
        t = log.times[i]
        lines.append(f"FLASER {len(r)} {values} {x:.6f} {y:.6f} {th:.6f} {x:.6f} {y:.6f} "
                     f"{th:.6f} {t:.3f} test {t:.3f}")
        lines.append(f"ODOM {x:.6f} {y:.6f} {th:.6f} 0 0 0 {t:.3f} test {t:.3f}")
    text = ("\n".join(lines) + "\n").encode()
    path = Path(path)
    path.write_bytes(gzip.compress(text) if path.suffix == ".gz" else text)
