"""Reader of CARMEN robot logs (plain, gzip, bzip2 or xz; streamed line by line) into a ScanLog.

Laser messages: old ``FLASER``/``RLASER``, ``ROBOTLASER1/2``, ``RAWLASER1..4``; odometry:
``ODOM``. Layouts and the old-format beam rule are in :mod:`romap.io._carmen_messages`.

One laser per log: ``laser=None`` takes the lowest-numbered laser present (1 = front). A laser
logged in several message families (CARMEN's logger writes the same scan as RAWLASER1,
ROBOTLASER1 and FLASER) is read from one family only, in the order ROBOTLASER (geometry and
poses), FLASER/RLASER (poses), RAWLASER (poses interpolated from ODOM); the other copies are
counted in ``skipped`` as ``NAME:duplicate``. See ``docs/logs.md`` for the no-return rule.
"""

from __future__ import annotations

import math
from collections import Counter
from contextlib import suppress
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from romap.errors import InputError
from romap.io._carmen_batch import BATCHED, LineBatches
from romap.io._carmen_messages import (
    LASER_MESSAGES,
    LaserRecord,
    MalformedLineError,
    parse_laser,
    parse_odom,
)
from romap.io._carmen_ranges import no_return_thresholds
from romap.io._compressed import log_lines
from romap.io._planar_tf import interpolate_poses, time_span, within, wrap
from romap.io.scan_bounds import ragged_scans
from romap.limits import MAX_BEAMS, MAX_RANGE
from romap.scan_log import ScanLog

#: Fields of a laser line besides its ranges, at most (ROBOTLASER has about 20).
_MAX_NON_BEAM_FIELDS = 64

__all__ = ["interpolate_poses", "mount", "read_carmen"]

#: Preference among message families that carry the same laser.
FAMILY_ORDER = ("ROBOT", "OLD", "RAW")
#: PARAMs giving the mounting of laser 1/2 on the robot (metres, metres, radians).
_OFFSET_PARAMS = {1: "robot_frontlaser", 2: "robot_rearlaser"}


def read_carmen(path: str | Path, *, lenient: bool = False, progress: bool = False,
                laser: int | None = None, max_range: float | None = None) -> ScanLog:
    """Read a CARMEN log into a :class:`ScanLog` (times in seconds, poses metres/radians).

    Args:
        path: the log, plain text or compressed (gzip, bzip2, xz; detected by magic bytes).
        lenient: skip malformed lines of known message types (counted in ``skipped`` as
            ``NAME:malformed``) and a corrupt compressed tail, instead of raising.
        progress: show a tqdm progress bar on stderr.
        laser: laser number to read (1 front, 2 rear, 3, 4); None = lowest present.
        max_range: readings at or beyond this many metres are no return; None = the rule of
            :func:`romap.io._carmen_ranges.no_return_thresholds`.

    Raises:
        InputError: unreadable file, malformed line (``FILE:LINE: NAME: field ...``), no laser
            message, or a RAWLASER-only log without ODOM.
    """
    path = Path(path)
    if max_range is not None and not (math.isfinite(max_range) and 0 < max_range <= MAX_RANGE):
        raise InputError(path, f"max_range must be a positive number of metres (at most "
                         f"{MAX_RANGE:g}), got {max_range}")
    records: dict[str, list[LaserRecord]] = {}
    odometry: list[tuple[float, float, float, float]] = []
    params: dict[str, float] = {}
    skipped: Counter[str] = Counter()

    def parse_line(name: str, tokens: list[str], number: int) -> None:
        """One laser or ODOM line, strictly (or skipped and counted with ``lenient``)."""
        try:
            if name in LASER_MESSAGES:
                if len(tokens) > MAX_BEAMS + _MAX_NON_BEAM_FIELDS:
                    msg = (f"{len(tokens)} fields, more than a scan of {MAX_BEAMS} beams "
                           "(romap's limit) has")
                    raise MalformedLineError(msg)
                record = parse_laser(tokens)
                records.setdefault(name, []).append(record)
            else:
                odometry.append(parse_odom(tokens))
        except MalformedLineError as err:
            if not lenient:
                raise InputError(path, f"{name}: {err}", number) from None
            skipped[f"{name}:malformed"] += 1

    batches = LineBatches(parse_line, records, odometry)
    n_lines = 0
    try:
        for number, raw_line in enumerate(log_lines(path, progress=progress, lenient=lenient,
                                                       skipped=skipped), start=1):
            first = raw_line.split(b" ", 1)[0]
            if first in BATCHED:  # parsed in chunks, with the same errors (_carmen_batch)
                n_lines += 1
                batches.add(first, number, raw_line)
                continue
            tokens = raw_line.decode("ascii", "replace").split()
            if not tokens:
                continue
            n_lines += 1
            name = tokens[0]
            if name.startswith("#"):
                continue
            if name in LASER_MESSAGES or name == "ODOM":
                batches.flush(name.encode())  # earlier lines of this message first, in order
                parse_line(name, tokens, number)
                continue
            if name == "PARAM" and len(tokens) >= 3:
                _remember_param(params, tokens[1], tokens[2])
            skipped[name if len(name) <= 40 else name[:37] + "..."] += 1
    except InputError as err:
        try:
            batches.flush_all()
        except InputError as earlier:  # an earlier bad line is the one to report
            if earlier.line is not None and (err.line is None or earlier.line < err.line):
                raise earlier from None
        raise
    batches.flush_all()
    if n_lines == 0:
        raise InputError(path, "empty file (no non-blank line), expected a CARMEN log")
    parsed = _Parsed(records, np.array(odometry, dtype=float).reshape(-1, 4), params, skipped)
    return _assemble(path, parsed, laser=laser, max_range=max_range)


def _remember_param(params: dict[str, float], key: str, value: str) -> None:
    if any(key.startswith(prefix) for prefix in _OFFSET_PARAMS.values()):
        with suppress(ValueError):
            params[key] = float(value)


def _choose(path: Path, records: dict[str, list[LaserRecord]], laser: int | None,
            skipped: Counter[str]) -> tuple[str, int]:
    """The family and laser to read; other lasers' and duplicate messages are counted."""
    present = sorted({LASER_MESSAGES[name][1] for name in records})
    if not present:
        names = ", ".join(LASER_MESSAGES)
        raise InputError(path, f"no laser message found (expected one of {names})")
    if laser is None:
        laser = present[0]
    elif laser not in present:
        raise InputError(path, f"no scans of laser {laser}; the log has laser(s) {present}")
    families = {LASER_MESSAGES[name][0] for name in records if LASER_MESSAGES[name][1] == laser}
    family = next(f for f in FAMILY_ORDER if f in families)
    for name, recs in records.items():
        fam, las = LASER_MESSAGES[name]
        if las != laser:
            skipped[f"{name}:other-laser"] += len(recs)
        elif fam != family:
            skipped[f"{name}:duplicate"] += len(recs)
    return family, laser


@dataclass
class _Parsed:
    """What the line loop collected: laser records by message name, (T, 4) odometry, mounting
    PARAMs, skipped-line counts."""

    records: dict[str, list[LaserRecord]]
    odometry: np.ndarray
    params: dict[str, float]
    skipped: Counter[str]


def _assemble(path: Path, parsed: _Parsed, *, laser: int | None,
              max_range: float | None) -> ScanLog:
    """The ScanLog of the chosen laser: poses, ragged ranges/angles, no-return applied."""
    records, odom, params, skipped = (parsed.records, parsed.odometry, parsed.params,
                                      parsed.skipped)
    family, laser = _choose(path, records, laser, skipped)
    scans = [r for name, recs in records.items() if LASER_MESSAGES[name] == (family, laser)
             for r in recs]
    times = np.array([r.time for r in scans])
    if family == "RAW":
        if len(odom) == 0:
            raise InputError(path, f"RAWLASER{laser} scans have no pose and the log has no ODOM")
        scans, times = _within_odometry(path, scans, times, odom, laser=laser,
                                        skipped=skipped)
        robot = interpolate_poses(odom, times)
        laser_poses = mount(robot, params, laser)
    else:
        laser_poses = np.array([r.laser_pose for r in scans], dtype=float)
        robot = np.array([r.robot_pose for r in scans], dtype=float)
    cache: dict[tuple[int, float, float], np.ndarray] = {}
    for r in scans:
        key = (len(r.ranges), r.start_angle, r.resolution)
        if key not in cache:
            cache[key] = r.start_angle + r.resolution * np.arange(len(r.ranges))
    ranges, angles, offsets = ragged_scans([r.ranges for r in scans],
                                           [cache[(len(r.ranges), r.start_angle, r.resolution)]
                                            for r in scans])
    widths = np.diff(offsets)
    thresholds = no_return_thresholds(ranges, widths, np.array([r.max_range for r in scans]),
                                      max_range)
    with np.errstate(invalid="ignore"):
        ranges[~(np.isfinite(ranges) & (ranges > 0)
                 & (ranges < np.repeat(thresholds, widths)))] = np.nan
    return ScanLog(times=times, laser_poses=laser_poses, robot_poses=robot, beam_ranges=ranges,
                   beam_angles=angles, offsets=offsets, max_ranges=thresholds, odometry=odom,
                   source=str(path), skipped=dict(skipped))


def _within_odometry(path: Path, scans: list[LaserRecord], times: np.ndarray, odom: np.ndarray,
                     *, laser: int, skipped: Counter[str],
                     ) -> tuple[list[LaserRecord], np.ndarray]:
    """The RAWLASER scans inside the ODOM time span (poses there are interpolated, outside they
    would be frozen at the first/last ODOM); the others are counted in ``skipped`` as
    ``RAWLASER<k>:outside-odometry``. InputError when none is inside."""
    span = time_span(odom)
    inside = within(span, times)
    if not inside.any():
        msg = (f"none of the {len(times)} RAWLASER{laser} scans ({times.min():.3f} to "
               f"{times.max():.3f} s) lies within the ODOM time span ({span[0]:.3f} to "
               f"{span[1]:.3f} s), so none has a pose")
        raise InputError(path, msg)
    if inside.all():
        return scans, times
    skipped[f"RAWLASER{laser}:outside-odometry"] += int((~inside).sum())
    return [r for r, keep in zip(scans, inside, strict=True) if keep], times[inside]


def mount(robot: np.ndarray, params: dict[str, float], laser: int) -> np.ndarray:
    """Laser poses from robot poses and the CARMEN mounting PARAMs of laser 1/2 (``..._offset``
    forward, ``..._side_offset`` left, metres; ``..._angular_offset`` radians; default 0)."""
    prefix = _OFFSET_PARAMS.get(laser, "")
    fwd = params.get(f"{prefix}_offset", 0.0)
    side = params.get(f"{prefix}_side_offset", 0.0)
    turn = params.get(f"{prefix}_angular_offset", 0.0)
    x, y, th = robot.T
    c, s = np.cos(th), np.sin(th)
    heading = wrap(th + turn)
    return np.stack([x + fwd * c - side * s, y + fwd * s + side * c, heading], axis=1)
