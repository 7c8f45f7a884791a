"""A log of aligned 2-D laser scans: what every log reader returns and line extraction consumes.

Scans may have different beam counts; rows are padded with NaN. A range of NaN means no return
(at or beyond maximum range, invalid, or padding). Poses are ``(x, y, theta)`` in metres and
radians in the world frame; beam angles are relative to the laser's heading.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


@dataclass
class ScanLog:
    """S laser scans with their poses.

    Attributes:
        times: (S,) timestamps in seconds.
        laser_poses: (S, 3) pose of the laser when the scan was taken.
        robot_poses: (S, 3) pose of the robot base (equal to the laser pose when unknown).
        ranges: (S, B) ranges in metres, NaN for no return or padding.
        angles: (S, B) beam angles in radians relative to the laser heading, NaN for padding.
        max_ranges: (S,) maximum range of the scanner for each scan, metres.
        odometry: (T, 4) ``time, x, y, theta`` of odometry (or trajectory) messages.
        source: where the log came from.
        skipped: message type -> number of lines skipped (unknown types, lenient errors).
    """

    times: np.ndarray
    laser_poses: np.ndarray
    robot_poses: np.ndarray
    ranges: np.ndarray
    angles: np.ndarray
    max_ranges: np.ndarray
    odometry: np.ndarray = field(default_factory=lambda: np.zeros((0, 4)))
    source: str = ""
    skipped: dict[str, int] = field(default_factory=dict)

    def __post_init__(self) -> None:
        self.times = np.asarray(self.times, dtype=float).reshape(-1)
        n = len(self.times)
        self.laser_poses = np.asarray(self.laser_poses, dtype=float).reshape(n, 3)
        self.robot_poses = np.asarray(self.robot_poses, dtype=float).reshape(n, 3)
        ranges = np.asarray(self.ranges, dtype=float)
        beams = ranges.shape[-1] if ranges.ndim >= 2 else (ranges.size // n if n else 0)
        self.ranges = ranges.reshape(n, beams)
        self.angles = np.asarray(self.angles, dtype=float).reshape(self.ranges.shape)
        self.max_ranges = np.asarray(self.max_ranges, dtype=float).reshape(n)
        self.odometry = np.asarray(self.odometry, dtype=float).reshape(-1, 4)

    def __len__(self) -> int:
        return len(self.times)

    def points(self, index: int) -> np.ndarray:
        """(K, 2) world-frame end points of the returns of scan ``index``, in beam order."""
        r, a = self.ranges[index], self.angles[index]
        ok = np.isfinite(r) & np.isfinite(a)
        x, y, th = self.laser_poses[index]
        return np.stack([x + r[ok] * np.cos(th + a[ok]), y + r[ok] * np.sin(th + a[ok])], axis=1)

    def all_points(self) -> np.ndarray:
        """(P, 2) world-frame end points of every return of every scan."""
        if len(self) == 0:
            return np.zeros((0, 2))
        th = self.laser_poses[:, 2:3] + self.angles
        x = self.laser_poses[:, 0:1] + self.ranges * np.cos(th)
        y = self.laser_poses[:, 1:2] + self.ranges * np.sin(th)
        ok = np.isfinite(x) & np.isfinite(y)
        return np.stack([x[ok], y[ok]], axis=1)
