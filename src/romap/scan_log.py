"""A log of aligned 2-D laser scans: what every log reader returns and line extraction consumes.

Scans may have different beam counts, so they are stored *ragged*: the beams of all scans lie
end to end in two flat arrays (ranges and angles), and scan ``k`` is the slice
``offsets[k]:offsets[k + 1]``. Memory is proportional to the beams kept, whatever the mix of
widths (one scan of 100,000 beams among 20,000 one-beam scans costs 120,000 beams, not
2,000,000,000). A range of NaN means no return (at or beyond maximum range, or invalid). Poses
are ``(x, y, theta)`` in metres and radians in the world frame; beam angles are relative to the
laser's heading.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np


@dataclass
class ScanLog:
    """S laser scans with their poses; P beams in all.

    Attributes:
        times: (S,) timestamps in seconds.
        laser_poses: (S, 3) pose of the laser when the scan was taken.
        robot_poses: (S, 3) pose of the robot base (equal to the laser pose when unknown).
        beam_ranges: (P,) ranges in metres of every beam of every scan, NaN for no return.
        beam_angles: (P,) beam angles in radians relative to the laser heading.
        offsets: (S + 1,) int64: scan ``k``'s beams are ``offsets[k]:offsets[k + 1]``.
        max_ranges: (S,) maximum range of the scanner for each scan, metres.
        odometry: (T, 4) ``time, x, y, theta`` of odometry (or trajectory) messages.
        source: where the log came from.
        skipped: message type -> number of lines skipped (unknown types, lenient errors).

    Build one from rows of beams (a 2-D array or one array per scan) with :meth:`from_rows`.
    """

    times: np.ndarray
    laser_poses: np.ndarray
    robot_poses: np.ndarray
    beam_ranges: np.ndarray
    beam_angles: np.ndarray
    offsets: np.ndarray
    max_ranges: np.ndarray
    odometry: np.ndarray = field(default_factory=lambda: np.zeros((0, 4)))
    source: str = ""
    skipped: dict[str, int] = field(default_factory=dict)

    def __post_init__(self) -> None:
        self.times = np.asarray(self.times, dtype=float).reshape(-1)
        n = len(self.times)
        self.laser_poses = np.asarray(self.laser_poses, dtype=float).reshape(n, 3)
        self.robot_poses = np.asarray(self.robot_poses, dtype=float).reshape(n, 3)
        self.offsets = np.asarray(self.offsets, dtype=np.int64).reshape(-1)
        if len(self.offsets) != n + 1 or self.offsets[0] != 0 or np.any(np.diff(self.offsets) < 0):
            msg = f"offsets must rise from 0 in {n + 1} steps, got {len(self.offsets)} values"
            raise ValueError(msg)
        beams = int(self.offsets[-1])
        self.beam_ranges = np.asarray(self.beam_ranges, dtype=float).reshape(beams)
        self.beam_angles = np.asarray(self.beam_angles, dtype=float).reshape(beams)
        self.max_ranges = np.asarray(self.max_ranges, dtype=float).reshape(n)
        self.odometry = np.asarray(self.odometry, dtype=float).reshape(-1, 4)

    @classmethod
    def from_rows(cls, *, ranges: np.ndarray | Sequence[np.ndarray],
                  angles: np.ndarray | Sequence[np.ndarray], **fields: object) -> ScanLog:
        """A log from per-scan rows: an (S, B) array or S arrays of any lengths each, for
        ``ranges`` and ``angles`` alike; the other fields as in the constructor."""
        n = len(np.asarray(fields["times"], dtype=float).reshape(-1))
        range_rows, angle_rows = _rows(ranges, n), _rows(angles, n)
        widths = [len(r) for r in range_rows]
        if widths != [len(a) for a in angle_rows]:
            raise ValueError("ranges and angles must have the same number of beams per scan")
        offsets = np.concatenate([[0], np.cumsum(widths, dtype=np.int64)]).astype(np.int64)
        flat = (np.concatenate(range_rows) if n else np.zeros(0),
                np.concatenate(angle_rows) if n else np.zeros(0))
        return cls(beam_ranges=flat[0], beam_angles=flat[1], offsets=offsets,
                   **fields)  # type: ignore[arg-type]

    def __len__(self) -> int:
        return len(self.times)

    @property
    def widths(self) -> np.ndarray:
        """(S,) number of beams of each scan."""
        return np.diff(self.offsets)

    def scan_ranges(self, index: int) -> np.ndarray:
        """Ranges of scan ``index`` (a view)."""
        return self.beam_ranges[self.offsets[index]:self.offsets[index + 1]]

    def scan_angles(self, index: int) -> np.ndarray:
        """Beam angles of scan ``index`` (a view)."""
        return self.beam_angles[self.offsets[index]:self.offsets[index + 1]]

    def beam_scans(self) -> np.ndarray:
        """(P,) index of the scan each beam belongs to."""
        return np.repeat(np.arange(len(self), dtype=np.int64), self.widths)

    def subset(self, index: np.ndarray | slice) -> ScanLog:
        """The log of the scans ``index`` (indices, a mask or a slice), odometry kept whole."""
        keep = np.arange(len(self))[index]
        widths = self.widths[keep]
        beams = np.concatenate([np.arange(self.offsets[k], self.offsets[k + 1]) for k in keep]
                               ) if len(keep) else np.zeros(0, dtype=np.int64)
        return ScanLog(times=self.times[keep], laser_poses=self.laser_poses[keep],
                       robot_poses=self.robot_poses[keep],
                       beam_ranges=self.beam_ranges[beams], beam_angles=self.beam_angles[beams],
                       offsets=np.concatenate([[0], np.cumsum(widths)]),
                       max_ranges=self.max_ranges[keep], odometry=self.odometry,
                       source=self.source, skipped=dict(self.skipped))

    def padded(self) -> tuple[np.ndarray, np.ndarray]:
        """(S, B) ranges and angles padded with NaN to the widest scan: for small logs of
        nearly equal widths (tests, writers), never for a log of unknown shape."""
        width = int(self.widths.max()) if len(self) else 0
        ranges = np.full((len(self), width), np.nan)
        angles = np.full((len(self), width), np.nan)
        column = np.arange(len(self.beam_ranges)) - np.repeat(self.offsets[:-1], self.widths)
        ranges[self.beam_scans(), column] = self.beam_ranges
        angles[self.beam_scans(), column] = self.beam_angles
        return ranges, angles

    def points(self, index: int) -> np.ndarray:
        """(K, 2) world-frame end points of the returns of scan ``index``, in beam order."""
        r, a = self.scan_ranges(index), self.scan_angles(index)
        ok = np.isfinite(r) & np.isfinite(a)
        x, y, th = self.laser_poses[index]
        return np.stack([x + r[ok] * np.cos(th + a[ok]), y + r[ok] * np.sin(th + a[ok])], axis=1)

    def all_points(self) -> np.ndarray:
        """(P, 2) world-frame end points of every return of every scan."""
        if len(self) == 0:
            return np.zeros((0, 2))
        scans = self.beam_scans()
        th = self.laser_poses[scans, 2] + self.beam_angles
        x = self.laser_poses[scans, 0] + self.beam_ranges * np.cos(th)
        y = self.laser_poses[scans, 1] + self.beam_ranges * np.sin(th)
        ok = np.isfinite(x) & np.isfinite(y)
        return np.stack([x[ok], y[ok]], axis=1)


def _rows(values: np.ndarray | Sequence[np.ndarray], n: int) -> list[np.ndarray]:
    """``values`` as ``n`` 1-D float arrays (an (n, B) array, or n sequences)."""
    if isinstance(values, np.ndarray) or (len(values) and np.isscalar(values[0])):
        array = np.asarray(values, dtype=float)
        width = array.shape[-1] if array.ndim >= 2 else (array.size // n if n else 0)
        return list(array.reshape(n, width))
    if len(values) != n:
        raise ValueError(f"expected {n} rows of beams, got {len(values)}")
    return [np.asarray(v, dtype=float).reshape(-1) for v in values]
