"""The kernel's scalar helpers give the numpy model code's bits, also at the edges."""

from __future__ import annotations

import math

import numpy as np

from romap.inference.kernel_terms import bin_of, fold
from romap.model.view import fold_angle


def _edges() -> np.ndarray:
    rng = np.random.default_rng(0)
    centres = np.arange(-8, 9) * (math.pi / 2)
    steps = np.arange(-4, 5)
    near = np.concatenate([centres + s * np.spacing(np.abs(centres) + 1.0) for s in steps])
    near = np.concatenate([near, np.nextafter(centres, np.inf), np.nextafter(centres, -np.inf)])
    return np.concatenate([near, rng.uniform(-2 * math.pi, 2 * math.pi, 5000), [0.0, -0.0]])


def test_fold_matches_fold_angle_bit_for_bit() -> None:
    x = _edges()
    got = np.array([fold(v) for v in x])
    np.testing.assert_array_equal(got, fold_angle(x))


def test_bin_is_floor_then_clamp() -> None:
    lo, width, nb = -2.0, 0.1, 40
    x = np.concatenate([lo + np.arange(-3, nb + 4) * width, _edges(), [-1e300, 1e300]])
    x = np.concatenate([x, np.nextafter(x, np.inf), np.nextafter(x, -np.inf)])
    want = np.clip(np.floor((x - lo) * (1.0 / width)), 0, nb - 1).astype(int)
    got = np.array([bin_of(v, lo, 1.0 / width, nb) for v in x])
    np.testing.assert_array_equal(got, want)
