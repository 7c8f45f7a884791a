"""Which CARMEN readings are no return: the per-scan maximum-range thresholds.

SICK LMS/PLS scanners (the lasers of nearly all CARMEN logs) report status codes instead of
ranges when nothing comes back: in the 80 m mode they appear as 81.83 to 81.91 m, just below
the 81.92 m ``maximum_range`` the newer messages carry. CARMEN itself assumes an 80 m maximum
for old-format messages. Some loggers cap no-return readings at a smaller sentinel instead
(the ACES log: 50.0 m in 620 readings, no reading above).
"""

from __future__ import annotations

import math

import numpy as np

#: Metres. CARMEN's maximum range of old-format (FLASER/RLASER) scans; also the cap on the
#: ``maximum_range`` field of new messages, below the SICK status codes 81.83-81.91 m.
CARMEN_MAX_RANGE = 80.0
#: A largest reading below :data:`CARMEN_MAX_RANGE` is a sentinel when it occurs in at least
#: this fraction of the old-format scans (and at least :data:`SENTINEL_MIN_COUNT` times).
SENTINEL_FRACTION = 0.01
SENTINEL_MIN_COUNT = 2


def no_return_thresholds(ranges: np.ndarray, widths: np.ndarray, message_max: np.ndarray,
                         max_range: float | None = None) -> np.ndarray:
    """(S,) thresholds in metres: a reading at or beyond its scan's threshold is no return.

    Args:
        ranges: (P,) readings of all scans end to end, metres.
        widths: (S,) beams of each scan (scan ``k`` follows the beams of scans ``0..k-1``).
        message_max: (S,) ``maximum_range`` field of each message, NaN for old-format scans.
        max_range: user override for every scan, metres; None applies the rule:
            new messages: ``min(maximum_range, CARMEN_MAX_RANGE)``; old-format scans:
            :data:`CARMEN_MAX_RANGE`, lowered to the largest reading of the old-format scans
            when that reading is below it and repeats as a sentinel (see
            :data:`SENTINEL_FRACTION`).
    """
    n = len(message_max)
    if max_range is not None:
        return np.full(n, float(max_range))
    thresholds = np.minimum(message_max, CARMEN_MAX_RANGE)
    old = np.isnan(message_max)
    if old.any():
        thresholds[old] = sentinel_threshold(ranges[np.repeat(old, widths)], int(old.sum()))
    return thresholds


def sentinel_threshold(ranges: np.ndarray, n_scans: int) -> float:
    """Threshold for the (P,) readings ``ranges`` of ``n_scans`` old-format scans: see
    :func:`no_return_thresholds`."""
    values = ranges[np.isfinite(ranges) & (ranges > 0)]
    if values.size == 0:
        return CARMEN_MAX_RANGE
    top = float(values.max())
    if top >= CARMEN_MAX_RANGE:
        return CARMEN_MAX_RANGE
    need = max(SENTINEL_MIN_COUNT, math.ceil(SENTINEL_FRACTION * n_scans))
    if int(np.count_nonzero(values == top)) >= need:
        return top
    return CARMEN_MAX_RANGE
