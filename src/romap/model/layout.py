"""The numba kernel's fixed feature layout: where each built-in template's features sit.

The kernel always computes all ``N_KERNEL`` built-in features; a model maps its own feature
vector onto this layout (templates it lacks get weight 0 and are dropped from the output).
"""

from __future__ import annotations

import numpy as np

BIAS = 0  # 3: W, D, O
LENGTH = 3  # 3: W, D, O
PAIRS = 6  # 6: WW, WD, WO, DD, DO, OO
ALIGNMENT = 12  # 1
INDENTATION = 13  # 1
RELATION = 14  # 4: distance D, angle D, distance O, angle O
NO_WALL = 18  # 2: D, O
VARIANCE = 20  # 1
DOOR_ROWS = 21  # 2: row indentation, row width
RECESS = 23  # 12: recess ends W, D, O; jamb pairs (flat, jamb) WW, WD, ..., OO
N_KERNEL = 35

PAIR_NAMES = ("WW", "WD", "WO", "DD", "DO", "OO")
#: Index of the unordered label pair (l1, l2) in ``PAIR_NAMES``.
PAIR_INDEX = np.array([[0, 1, 2], [1, 3, 4], [2, 4, 5]], dtype=np.int64)
