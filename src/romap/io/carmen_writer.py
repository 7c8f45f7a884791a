"""Write a :class:`~romap.scan_log.ScanLog` as a CARMEN log that CARMEN readers accept.

Layouts (fields separated by one space, as in the shared Radish logs):

* ``FLASER n r1..rn x y theta odom_x odom_y odom_theta ipc_time host logger_time`` for scans
  whose beams follow CARMEN's old-format rule for their count
  (:func:`romap.io._carmen_messages.old_laser_geometry`: 181 or 361 beams over 180 degrees from
  -90 degrees, 180 or 360 beams one step short of +90 degrees, as the shared Radish logs);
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
from romap.io._carmen_messages import old_laser_geometry
from romap.io.atomic import atomic_write_bytes
from romap.scan_log import ScanLog

HOST = "romap-sim"
#: Beam counts whose old-format layout is a FLASER scan (the readers guess other counts).
_FLASER_COUNTS = (180, 181, 360, 361)


def flaser_compatible(log: ScanLog) -> bool:
    """True when every scan's beam angles are what a reader infers from a FLASER line of that
    many beams (CARMEN's rule for 180, 181, 360 and 361 beams)."""
    widths = log.widths
    if not np.isin(widths, _FLASER_COUNTS).all() or not np.isfinite(log.beam_angles).all():
        return False
    column = np.arange(len(log.beam_angles)) - np.repeat(log.offsets[:-1], widths)
    geometry = {n: old_laser_geometry(n) for n in _FLASER_COUNTS}
    start = np.array([geometry[n][0] for n in widths])
    step = np.array([geometry[n][1] for n in widths])
    expected = np.repeat(start, widths) + np.repeat(step, widths) * column
    return bool(np.allclose(log.beam_angles, expected, atol=1e-9))


def format_carmen(log: ScanLog, *, header: str = "", message: str = "auto",
                  host: str = HOST) -> str:
    """The text of a CARMEN log of ``log``; ``message`` is "auto", "FLASER" or "ROBOTLASER1";
    ``host`` fills the ipc host field."""
    if message == "auto":
        message = "FLASER" if flaser_compatible(log) else "ROBOTLASER1"
    if message == "FLASER" and not flaser_compatible(log):
        raise RomapError("FLASER needs 181 or 361 beams from -90 to +90 degrees (or 180, 360 "
                         "ending a step short); "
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
        lines.append(f"ODOM {rx} {ry} {rth} {tv[k]:.6f} {rv[k]:.6f} 0.000000 {t} {host} {t}")
        r = np.where(np.isfinite(log.scan_ranges(k)), log.scan_ranges(k), log.max_ranges[k])
        r = np.minimum(r, log.max_ranges[k])
        text = " ".join(f"{v:.3f}" for v in r)
        n = len(r)
        if message == "FLASER":
            lines.append(f"FLASER {n} {text} {x} {y} {th} {rx} {ry} {rth} {t} {host} {t}")
        else:
            a = log.scan_angles(k)
            res = (a[-1] - a[0]) / (n - 1) if n > 1 else 0.0
            fov = res * n if n > 1 and abs(res * n - 2 * np.pi) < 1e-6 else a[-1] - a[0]
            lines.append(f"ROBOTLASER1 0 {a[0]:.9f} {fov:.9f} {res:.9f} {log.max_ranges[k]:.3f} "
                         f"0.010000 0 {n} {text} 0 {x} {y} {th} {rx} {ry} {rth} {tv[k]:.6f} "
                         f"{rv[k]:.6f} 0.000000 0.000000 1000000.000000 {t} {host} {t}")
    return "\n".join(lines) + "\n"


def write_carmen(log: ScanLog, path: str | Path, *, header: str = "",
                 message: str = "auto", host: str = HOST) -> str:
    """Write ``log`` to ``path`` atomically (gzipped for ``.gz``); returns the message used."""
    text = format_carmen(log, header=header, message=message, host=host)
    data = text.encode("ascii")
    if str(path).endswith(".gz"):
        data = gzip.compress(data, mtime=0)
    atomic_write_bytes(path, data)
    return "FLASER" if "\nFLASER " in text else "ROBOTLASER1"
