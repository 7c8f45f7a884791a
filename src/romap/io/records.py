"""Checks shared by the JSON and CSV readers: one segment record at a time, then the whole map.

Each reader turns its own syntax into plain Python values and hands them to :class:`MapBuilder`,
which checks their meaning (finite coordinates, non-zero length, known labels, unique ids, valid
marginals, consistent optional columns) and raises :class:`~romap.errors.InputError` naming the
file and the line of the offending segment. Keeping the checks here means both formats reject the
same things with the same words.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np

from romap.errors import InputError
from romap.labels import LABEL_CODES, N_LABELS, UNLABELLED
from romap.limits import MAX_COORDINATE  # beyond it lengths and frames overflow
from romap.segment_map import LEFT, NO_HALLWAY, NO_SIDE, RIGHT, HallwayFrame, SegmentMap

#: Marginals must sum to 1 within this absolute tolerance.
MARGINAL_SUM_TOLERANCE = 1e-6
#: A hallway axis must be a unit vector within this absolute tolerance on its norm.
AXIS_NORM_TOLERANCE = 1e-6
#: Side names used in JSON and CSV files, and the codes they stand for.
SIDE_NAMES = {"left": LEFT, "right": RIGHT}
SIDE_OF_CODE = {LEFT: "left", RIGHT: "right"}
#: Largest hallway id or support count accepted (keeps values inside int64 arrays).
MAX_COUNT = 2**62
_LABEL_LIST = ", ".join(LABEL_CODES)
_UNSEEN = object()  # no segment so far says whether the map has marginals


def side_name(code: int) -> str | None:
    """``"left"``, ``"right"`` or None for a side code."""
    return SIDE_OF_CODE.get(int(code))


def label_code(value: int) -> str | None:
    """``"W"``/``"D"``/``"O"`` or None for a label value."""
    return None if int(value) < 0 else LABEL_CODES[int(value)]


def marginals_of(seg_map: SegmentMap, i: int) -> list[float] | None:
    """Segment ``i``'s marginals as written to a file, or None (null) when the map has none or
    the segment was not labelled (NaN)."""
    if seg_map.marginals is None or not np.all(np.isfinite(seg_map.marginals[i])):
        return None
    return [float(p) for p in seg_map.marginals[i]]


def check_readable(text: str, path: str | Path, parse: Callable[[str], object]) -> None:
    """Refuse to write ``text`` to ``path`` when romap's own reader (``parse``) would refuse it:
    whatever romap writes, romap reads. The reason is the reader's, without its line number."""
    try:
        parse(text)
    except InputError as err:
        raise InputError(path, f"cannot be written, romap could not read it back: "
                         f"{err.reason}") from None


def to_float(value: float | int) -> float:
    """``float(value)``, with integers too large for a float mapped to infinity."""
    try:
        return float(value)
    except OverflowError:
        return math.inf if value > 0 else -math.inf


class MapBuilder:
    """Collects validated segment records and builds a :class:`SegmentMap` from them."""

    def __init__(self, path: str | Path | None) -> None:
        self.path = path
        self.ids: list[str] = []
        self.first_line: dict[str, int | None] = {}
        self.coords: list[tuple[float, float, float, float]] = []
        self.hallways: list[int] = []
        self.sides: list[int] = []
        self.true_labels: list[int] = []
        self.labels: list[int] = []
        self.marginals: list[tuple[float, float, float] | None] = []
        self.support: list[int | None] = []
        self.scan_support: list[int | None] = []

    def fail(self, reason: str, line: int | None) -> InputError:
        """The error to raise for ``reason`` at ``line`` of this builder's file."""
        return InputError(self.path, reason, line)

    def add(
        self,
        line: int | None,
        seg_id: str,
        start: Sequence[float],
        end: Sequence[float],
        *,
        hallway: int | None = None,
        side: str | None = None,
        true_label: str | None = None,
        label: str | None = None,
        marginals: Sequence[float] | None = None,
        support: int | None = None,
        scan_support: int | None = None,
    ) -> None:
        """Check one segment and keep it; raise :class:`InputError` at ``line`` if it is bad."""
        if not seg_id or not seg_id.isprintable() or seg_id != seg_id.strip():
            msg = f"segment id {seg_id!r} is not a non-empty printable name without outer spaces"
            raise self.fail(msg, line)
        if seg_id in self.first_line:
            first = self.first_line[seg_id]
            where = f" (first on line {first})" if first is not None else ""
            raise self.fail(f"duplicate segment id {seg_id!r}{where}", line)
        xy = tuple(to_float(v) for v in (*start, *end))
        if not all(math.isfinite(v) for v in xy):
            raise self.fail(f"segment {seg_id!r} has a non-finite coordinate", line)
        if not all(abs(v) <= MAX_COORDINATE for v in xy):
            raise self.fail(f"segment {seg_id!r} has a coordinate beyond 1e9 m", line)
        if xy[0] == xy[2] and xy[1] == xy[3]:
            raise self.fail(f"segment {seg_id!r} has zero length", line)
        if hallway is not None and not 0 <= hallway < MAX_COUNT:
            msg = f"segment {seg_id!r} has hallway {hallway}, expected an integer >= 0 or none"
            raise self.fail(msg, line)
        if side is not None and side not in SIDE_NAMES:
            msg = f"segment {seg_id!r} has unknown side {side!r}, expected left, right or none"
            raise self.fail(msg, line)
        codes = [self._label(seg_id, c, line) for c in (true_label, label)]
        probs = None if marginals is None else self._marginals(seg_id, marginals, line)
        for name, count in (("support", support), ("scan_support", scan_support)):
            if count is not None and not 0 <= count < MAX_COUNT:
                msg = f"segment {seg_id!r} has {name} {count}, expected an integer >= 0"
                raise self.fail(msg, line)
        # Marginals may be left out (null) for a segment without a predicted label only.
        self._check_all_or_none(seg_id, line, support=support, scan_support=scan_support,
                                **({} if label is None and probs is None else
                                   {"marginals": probs}))
        self.first_line[seg_id] = line
        self.ids.append(seg_id)
        self.coords.append(xy)  # type: ignore[arg-type]
        self.hallways.append(NO_HALLWAY if hallway is None else int(hallway))
        self.sides.append(NO_SIDE if side is None else SIDE_NAMES[side])
        self.true_labels.append(codes[0])
        self.labels.append(codes[1])
        self.marginals.append(probs)
        self.support.append(support)
        self.scan_support.append(scan_support)

    def _label(self, seg_id: str, code: str | None, line: int | None) -> int:
        if code is None:
            return UNLABELLED
        if code not in LABEL_CODES:
            msg = f"segment {seg_id!r} has unknown label {code!r}, expected {_LABEL_LIST} or none"
            raise self.fail(msg, line)
        return LABEL_CODES.index(code)

    def _marginals(self, seg_id: str, values: Sequence[float], line: int | None,
                   ) -> tuple[float, float, float]:
        probs = tuple(to_float(v) for v in values)
        if len(probs) != N_LABELS:
            msg = f"segment {seg_id!r} has {len(probs)} marginals, expected {N_LABELS} (W, D, O)"
            raise self.fail(msg, line)
        if not all(math.isfinite(p) and 0.0 <= p <= 1.0 for p in probs):
            msg = f"segment {seg_id!r} has a marginal outside [0, 1]"
            raise self.fail(msg, line)
        total = math.fsum(probs)
        if abs(total - 1.0) > MARGINAL_SUM_TOLERANCE:
            msg = f"segment {seg_id!r} has marginals summing to {total!r}, expected 1"
            raise self.fail(msg, line)
        return probs  # type: ignore[return-value]

    def _check_all_or_none(self, seg_id: str, line: int | None, **values: object) -> None:
        if not self.ids:
            return
        given = [m for m, code in zip(self.marginals, self.labels, strict=True)
                 if m is not None or code >= 0]
        previous = {"marginals": given[0] if given else _UNSEEN, "support": self.support[0],
                    "scan_support": self.scan_support[0]}
        for name, value in values.items():
            if previous[name] is _UNSEEN:
                continue
            if (value is None) != (previous[name] is None):
                msg = (f"segment {seg_id!r} {'lacks' if value is None else 'has'} {name} but "
                       f"segment {self.ids[0]!r} {'has' if value is None else 'lacks'} them; "
                       "give them for every segment or for none")
                raise self.fail(msg, line)

    def build(self, *, frames: dict[int, HallwayFrame] | None = None, units: str = "m",
              frame: str = "map", source: str = "") -> SegmentMap:
        """The map of all records added (none gives an empty map: romap writes one for a log
        from which nothing was extracted, and reads what it writes)."""
        arr = np.asarray(self.coords, dtype=float).reshape(-1, 4)
        has_marginals = any(m is not None for m in self.marginals)
        no_marginals = (np.nan, np.nan, np.nan)
        return SegmentMap(
            starts=arr[:, :2], ends=arr[:, 2:], ids=list(self.ids),
            hallways=np.asarray(self.hallways, dtype=np.int64),
            sides=np.asarray(self.sides, dtype=np.int8),
            true_labels=np.asarray(self.true_labels, dtype=np.int8),
            labels=np.asarray(self.labels, dtype=np.int8),
            marginals=(np.asarray([no_marginals if m is None else m for m in self.marginals],
                                  dtype=float) if has_marginals else None),
            frames=dict(frames or {}),
            support=(None if not self.ids or self.support[0] is None
                     else np.asarray(self.support)),
            scan_support=(None if not self.ids or self.scan_support[0] is None
                          else np.asarray(self.scan_support)),
            units=units, frame=frame, source=source,
        )


def check_frame(path: str | Path | None, hallway: int, origin: Sequence[float], *,
                axis: Sequence[float], width: float, line: int | None) -> HallwayFrame:
    """A validated :class:`HallwayFrame`: finite origin, unit axis, positive finite width."""
    if not 0 <= hallway < MAX_COUNT:
        raise InputError(path, f"hallway id {hallway} out of range, expected 0 <= id < 2**62",
                         line)
    values = [to_float(v) for v in (*origin, *axis, width)]
    if not all(math.isfinite(v) for v in values):
        raise InputError(path, f"hallway {hallway} has a non-finite origin, axis or width", line)
    ox, oy, ax, ay, w = values
    if not all(abs(v) <= MAX_COORDINATE for v in values):
        raise InputError(path, f"hallway {hallway} has an origin or width beyond 1e9 m", line)
    if abs(math.hypot(ax, ay) - 1.0) > AXIS_NORM_TOLERANCE:
        raise InputError(path, f"hallway {hallway} axis ({ax!r}, {ay!r}) is not a unit vector",
                         line)
    if w <= 0:
        raise InputError(path, f"hallway {hallway} has width {w!r}, expected > 0", line)
    return HallwayFrame(origin=(ox, oy), axis=(ax, ay), width=w)
