"""Parsers of single CARMEN log lines: tokens -> numbers, with errors that name the field.

Layouts follow CARMEN's own reader (``readlog.c``):

* ``FLASER|RLASER n r1..rn x y theta odom_x odom_y odom_theta ipc_time [host logger_time]``
  (old format; no beam geometry, see :func:`old_laser_geometry`).
* ``ROBOTLASER1|2 type start fov res max_range accuracy remission_mode n r1..rn
  n_rem rem1..rem_n_rem laser_x laser_y laser_theta robot_x robot_y robot_theta
  tv rv forward_safety side_safety turn_axis ipc_time [host logger_time]``
* ``RAWLASER1..4 type start fov res max_range accuracy remission_mode n r1..rn
  n_rem rem1..rem_n_rem ipc_time [host logger_time]`` (no pose).
* ``ODOM x y theta tv rv accel ipc_time [host logger_time]``.

Field counts in messages include the message name (like ``awk``'s ``NF``).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from romap.io.numbers import parse_decimal

#: Message name -> (family, laser number). FLASER/RLASER are the front/rear laser (1/2).
LASER_MESSAGES: dict[str, tuple[str, int]] = {
    "FLASER": ("OLD", 1),
    "RLASER": ("OLD", 2),
    "ROBOTLASER1": ("ROBOT", 1),
    "ROBOTLASER2": ("ROBOT", 2),
    **{f"RAWLASER{k}": ("RAW", k) for k in range(1, 5)},
}
#: Largest beam or remission count accepted in a message (guards against absurd allocations).
MAX_BEAMS = 100_000
_HEADER = ("laser_type", "start_angle", "field_of_view", "angular_resolution",
           "maximum_range", "accuracy", "remission_mode", "num_readings")
_POSES = ("laser_x", "laser_y", "laser_theta", "robot_x", "robot_y", "robot_theta")
_OLD_POSES = ("x", "y", "theta", "odom_x", "odom_y", "odom_theta")
_ROBOT_TAIL = ("tv", "rv", "forward_safety_dist", "side_safety_dist", "turn_axis",
               "ipc_timestamp")
_ODOM = ("x", "y", "theta", "tv", "rv", "accel", "ipc_timestamp")
_TRAILER = 2  # optional ``host logger_timestamp`` after the ipc timestamp


class MalformedLineError(Exception):
    """A line of a known message type that does not follow its layout (the text names why)."""


@dataclass(frozen=True, slots=True)
class LaserRecord:
    """One laser message. Angles in radians, ranges in metres; poses ``(x, y, theta)``."""

    name: str
    time: float
    ranges: np.ndarray
    start_angle: float
    resolution: float
    max_range: float  # NaN: the message has none (old format)
    laser_pose: tuple[float, float, float] | None
    robot_pose: tuple[float, float, float] | None


def old_laser_geometry(n: int) -> tuple[float, float]:
    """``(start_angle, resolution)`` in radians of an old-format scan of ``n`` beams.

    CARMEN's rule (``carmen_laser_guess_angle_increment``, also GMapping's): the first beam is
    at -90 degrees; 180/181 beams are 1 degree apart, 360/361 beams 0.5 degree (so 180 and 360
    beams end one step short of +90 degrees: a 181/361 scan with its last beam dropped); any
    other count spreads the beams over 180 degrees, both ends included. 400/401 beams are
    SICK's 100-degree, 0.25-degree mode: CARMEN starts them at -90 degrees too, which puts the
    scan off to the right; romap centres them instead (first beam at -50 degrees).
    """
    if n in (180, 181):
        return -math.pi / 2.0, math.pi / 180.0
    if n in (360, 361):
        return -math.pi / 2.0, math.pi / 360.0
    if n in (400, 401):
        return -math.radians(50.0), math.pi / 720.0
    return -math.pi / 2.0, (math.pi / (n - 1) if n > 1 else 0.0)


def _show(token: str) -> str:
    return repr(token if len(token) <= 24 else token[:21] + "...")


def _int(tokens: list[str], i: int, name: str, lo: int, hi: int) -> int:
    if i >= len(tokens):
        raise MalformedLineError(f"line ends before field '{name}' (field {i + 1})")
    try:
        value = int(tokens[i])
    except ValueError:
        raise MalformedLineError(f"field '{name}' is not an integer {_show(tokens[i])}") from None
    if not lo <= value <= hi:
        raise MalformedLineError(f"field '{name}' must be in {lo}..{hi}, got {value}")
    return value


def _floats(tokens: list[str], lo: int, hi: int, names: Callable[[int], str]) -> np.ndarray:
    """Numbers of ``tokens[lo:hi]``; ``names(k)`` names field ``lo + k`` in errors."""
    part = tokens[lo:hi]
    try:
        if any("_" in token for token in part):  # float() reads 1_0 as 10
            raise ValueError
        return np.array(part, dtype=float)
    except ValueError:
        for k, token in enumerate(part):
            if parse_decimal(token) is None:
                msg = f"field '{names(k)}' is not a number {_show(token)}"
                raise MalformedLineError(msg) from None
        raise MalformedLineError(f"fields {lo + 1}..{hi} are not numbers") from None


def _numbers(tokens: list[str], lo: int, fields: tuple[str, ...]) -> list[float]:
    """Finite numbers of the few fields ``tokens[lo:lo + len(fields)]`` named ``fields``."""
    out = []
    for name, token in zip(fields, tokens[lo:lo + len(fields)], strict=True):
        value = parse_decimal(token)
        if value is None:
            raise MalformedLineError(f"field '{name}' is not a number {_show(token)}")
        if not math.isfinite(value):
            raise MalformedLineError(f"field '{name}' is not finite: {token}")
        out.append(value)
    return out


def _count(tokens: list[str], need: int, what: str) -> None:
    """Require ``need`` fields up to the ipc timestamp plus at most the 2 optional trailers."""
    if not need <= len(tokens) <= need + _TRAILER:
        raise MalformedLineError(f"expected {need + _TRAILER} fields for {what} "
                                 f"(at least {need}), got {len(tokens)}")


def parse_old_laser(tokens: list[str]) -> LaserRecord:
    """FLASER / RLASER line (old format)."""
    name = tokens[0]
    n = _int(tokens, 1, "num_readings", 1, MAX_BEAMS)
    _count(tokens, n + 9, f"{name} with {n} beams")
    ranges = _floats(tokens, 2, 2 + n, lambda k: f"range[{k}]")
    tail = _numbers(tokens, 2 + n, (*_OLD_POSES, "ipc_timestamp"))
    start, step = old_laser_geometry(n)
    return LaserRecord(name, tail[6], ranges, start, step, math.nan,
                       (tail[0], tail[1], tail[2]), (tail[3], tail[4], tail[5]))


def _parse_header(tokens: list[str]) -> tuple[list[float], int, np.ndarray, int]:
    """Geometry header, ranges and the index just after the remissions of a new-format line."""
    if len(tokens) < 9:
        msg = f"expected at least 9 fields for {tokens[0]}, got {len(tokens)}"
        raise MalformedLineError(msg)
    _int(tokens, 1, "laser_type", -(2**31), 2**31)
    header = _numbers(tokens, 2, _HEADER[1:6])
    if header[3] <= 0:
        raise MalformedLineError(f"field 'maximum_range' must be positive, got {header[3]}")
    _int(tokens, 7, "remission_mode", -(2**31), 2**31)
    n = _int(tokens, 8, "num_readings", 1, MAX_BEAMS)
    if len(tokens) < 10 + n:
        raise MalformedLineError(f"expected at least {10 + n} fields for {tokens[0]} with "
                                 f"{n} beams, got {len(tokens)}")
    ranges = _floats(tokens, 9, 9 + n, lambda k: f"range[{k}]")
    n_rem = _int(tokens, 9 + n, "num_remissions", 0, MAX_BEAMS)
    return header, n, ranges, 10 + n + n_rem


def parse_robot_laser(tokens: list[str]) -> LaserRecord:
    """ROBOTLASER1/2 line: geometry, ranges, laser and robot pose."""
    header, n, ranges, at = _parse_header(tokens)
    _count(tokens, at + 12, f"{tokens[0]} with {n} beams and {at - 10 - n} remissions")
    _floats(tokens, 10 + n, at, lambda k: f"remission[{k}]")
    tail = _numbers(tokens, at, (*_POSES, *_ROBOT_TAIL))
    return LaserRecord(tokens[0], tail[11], ranges, header[0], header[2], header[3],
                       (tail[0], tail[1], tail[2]), (tail[3], tail[4], tail[5]))


def parse_raw_laser(tokens: list[str]) -> LaserRecord:
    """RAWLASER1..4 line: geometry and ranges, no pose."""
    header, n, ranges, at = _parse_header(tokens)
    _count(tokens, at + 1, f"{tokens[0]} with {n} beams and {at - 10 - n} remissions")
    _floats(tokens, 10 + n, at, lambda k: f"remission[{k}]")
    (time,) = _numbers(tokens, at, ("ipc_timestamp",))
    return LaserRecord(tokens[0], time, ranges, header[0], header[2], header[3], None, None)


def parse_odom(tokens: list[str]) -> tuple[float, float, float, float]:
    """ODOM line -> ``(time, x, y, theta)``."""
    _count(tokens, 8, "ODOM")
    values = _numbers(tokens, 1, _ODOM)
    return values[6], values[0], values[1], values[2]


def parse_laser(tokens: list[str]) -> LaserRecord:
    """Any laser message named in :data:`LASER_MESSAGES`."""
    family = LASER_MESSAGES[tokens[0]][0]
    if family == "OLD":
        return parse_old_laser(tokens)
    if family == "ROBOT":
        return parse_robot_laser(tokens)
    return parse_raw_laser(tokens)
