"""Write a :class:`~romap.scan_log.ScanLog` as a CARMEN log that CARMEN readers accept.

Layouts (fields separated by one space, as in the shared Radish logs):

* ``FLASER n r1..rn x y theta odom_x odom_y odom_theta ipc_time host logger_time`` for 180-degree
  scans of 181 or 361 beams (CARMEN's old format: first beam at -90 degrees, 1 or 0.5 degree
  apart, both ends included);
* ``ROBOTLASER1 type start fov res max_range accuracy remission_mode n r1..rn 0 laser_x laser_y
  laser_theta robot_x robot_y robot_theta tv rv forward_safety side_safety turn_axis ipc_time
  host logger_time`` for any other beam layout, since it carries the geometry;
* ``ODOM x y theta tv rv accel ipc_time host logger_time`` before each scan.

A beam with no return (NaN) is written as the scan's maximum range, the convention of SICK
scanners in CARMEN logs. Ranges have millimetre precision, poses micrometres, beam angles
nanoradians (so that 500 beams do not accumulate a rounding error). A path
ending in ``.gz`` is gzipped (reproducibly: no time stamp in the gzip header).
"""

from __future__ import annotations

import gzip
from pathlib import Path

import numpy as np

from romap.errors import RomapError
from romap.io.atomic import atomic_write_bytes
from romap.scan_log import ScanLog

HOST = "romap-sim"
#: FLASER's fixed beam layouts: beam count -> angular step (radians) over [-90, +90] degrees.
_FLASER_LAYOUTS = {181: np.pi / 180, 361: np.pi / 360}


def flaser_compatible(angles: np.ndarray) -> bool:
    """True when every scan's beam angles are CARMEN's 181- or 361-beam FLASER layout."""
    a = np.asarray(angles, float)
    n = a.shape[1] if a.ndim == 2 else 0
    if n not in _FLASER_LAYOUTS or not np.all(np.isfinite(a)):
        return False
    expected = -np.pi / 2 + _FLASER_LAYOUTS[n] * np.arange(n)
    return bool(np.allclose(a, expected[None, :], atol=1e-9))


def format_carmen(log: ScanLog, *, header: str = "", message: str = "auto") -> str:
    """The text of a CARMEN log of ``log``; ``message`` is "auto", "FLASER" or "ROBOTLASER1"."""
    if message == "auto":
        message = "FLASER" if flaser_compatible(log.angles) else "ROBOTLASER1"
    if message == "FLASER" and not flaser_compatible(log.angles):
        raise RomapError("FLASER needs 181 or 361 beams from -90 to +90 degrees; "
                         "use ROBOTLASER1 for other scanners")
    if message not in ("FLASER", "ROBOTLASER1"):
        raise RomapError(f"unknown CARMEN laser message {message!r}, expected FLASER or "
                         "ROBOTLASER1")
    lines = ["# CARMEN Logfile", "# file format is one message per line",
             "# message_name [message contents] ipc_timestamp ipc_hostname logger_timestamp"]
    lines += [f"# {row}" for row in header.splitlines() if row.strip()]
    poses, times = log.laser_poses, log.times
    dt = np.diff(times, prepend=times[0] - 1.0) if len(times) else np.zeros(0)
    dt[dt <= 0] = 1.0
    step = np.diff(poses[:, :2], axis=0, prepend=poses[:1, :2])
    tv = np.hypot(step[:, 0], step[:, 1]) / dt
    rv = np.angle(np.exp(1j * np.diff(poses[:, 2], prepend=poses[:1, 2]))) / dt
    for k in range(len(log)):
        t = f"{times[k]:.6f}"
        x, y, th = (f"{v:.6f}" for v in poses[k])
        rx, ry, rth = (f"{v:.6f}" for v in log.robot_poses[k])
        lines.append(f"ODOM {rx} {ry} {rth} {tv[k]:.6f} {rv[k]:.6f} 0.000000 {t} {HOST} {t}")
        r = np.where(np.isfinite(log.ranges[k]), log.ranges[k], log.max_ranges[k])
        r = np.minimum(r, log.max_ranges[k])
        text = " ".join(f"{v:.3f}" for v in r)
        n = len(r)
        if message == "FLASER":
            lines.append(f"FLASER {n} {text} {x} {y} {th} {rx} {ry} {rth} {t} {HOST} {t}")
        else:
            a = log.angles[k]
            res = (a[-1] - a[0]) / (n - 1) if n > 1 else 0.0
            fov = res * n if n > 1 and abs(res * n - 2 * np.pi) < 1e-6 else a[-1] - a[0]
            lines.append(f"ROBOTLASER1 0 {a[0]:.9f} {fov:.9f} {res:.9f} {log.max_ranges[k]:.3f} "
                         f"0.010000 0 {n} {text} 0 {x} {y} {th} {rx} {ry} {rth} {tv[k]:.6f} "
                         f"{rv[k]:.6f} 0.000000 0.000000 1000000.000000 {t} {HOST} {t}")
    return "\n".join(lines) + "\n"


def write_carmen(log: ScanLog, path: str | Path, *, header: str = "",
                 message: str = "auto") -> str:
    """Write ``log`` to ``path`` atomically (gzipped for ``.gz``); returns the message used."""
    text = format_carmen(log, header=header, message=message)
    data = text.encode("ascii")
    if str(path).endswith(".gz"):
        data = gzip.compress(data, mtime=0)
    atomic_write_bytes(path, data)
    return "FLASER" if "\nFLASER " in text else "ROBOTLASER1"
