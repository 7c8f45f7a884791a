"""Fusion tests each candidate pair in its canonical cell only: the groups are the old ones.

The old ``_union_groups`` (every shared grid key visited) is kept here as the reference; fusion
with it and with the shipped one must give identical groups and identical fused lines on
random lines and on the scan lines of a real log.
"""

from __future__ import annotations

from pathlib import Path

import numba
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from romap.scans import fusion
from romap.scans.extract import ScanLines, extract_lines
from romap.scans.fusion import FusionParams, fuse_groups
from tests.scans.test_fusion import lines_from_points, points_on


@numba.njit
def old_union_groups(keys, members, t_lo, t_hi, starts, ends, lengths, cos_tol,  # noqa: PLR0917
                     offset_tol, gap_tol, overlap_offset_tol, overlap_fraction, reach, n):
    """The union-find before canonical cells: every pair under every key it shares."""
    parent = np.arange(n)
    m = len(keys)
    a = 0
    while a < m:
        b = a
        while b < m and keys[b] == keys[a]:
            b += 1
        for p in range(a, b):
            i = members[p]
            for q in range(p + 1, b):
                if t_lo[q] > t_hi[p] + reach:
                    break
                j = members[q]
                ri = fusion._find(parent, i)
                rj = fusion._find(parent, j)
                if ri == rj:
                    continue
                if fusion._compatible(starts, ends, lengths, i, j, cos_tol, offset_tol, gap_tol,
                                      overlap_offset_tol, overlap_fraction):
                    parent[max(ri, rj)] = min(ri, rj)
        a = b
    for i in range(n):
        parent[i] = fusion._find(parent, i)
    return parent


def old_fuse_groups(lines: ScanLines, monkeypatch: pytest.MonkeyPatch,
                    params: FusionParams | None = None) -> tuple[ScanLines, np.ndarray]:
    with monkeypatch.context() as patch:
        patch.setattr(fusion, "_union_groups",
                      lambda *args: old_union_groups(*args[:-3]))
        return fuse_groups(lines, params)


def assert_same_fusion(lines: ScanLines, monkeypatch: pytest.MonkeyPatch,
                       params: FusionParams | None = None) -> int:
    new, new_assignment = fuse_groups(lines, params)
    old, old_assignment = old_fuse_groups(lines, monkeypatch, params)
    np.testing.assert_array_equal(new_assignment, old_assignment)
    for name in ("starts", "ends", "counts", "moments", "first", "last"):
        np.testing.assert_array_equal(getattr(new, name), getattr(old, name))
    return len(new)


def random_lines(seed: int, n: int, spread: float) -> ScanLines:
    rng = np.random.default_rng(seed)
    pieces = []
    for _ in range(n):
        a = rng.uniform(-spread, spread, 2)
        ang = rng.choice([0.0, np.pi / 2, 0.3, 1.2]) + rng.normal(0, 0.03)
        b = a + rng.uniform(0.05, 6.0) * np.array([np.cos(ang), np.sin(ang)])
        pts = points_on(a, b, int(rng.integers(5, 30))) + rng.normal(0, 0.01, (1, 2))
        pieces.append((pts, int(rng.integers(0, 8))))
    return lines_from_points(pieces)


@pytest.mark.parametrize(("seed", "n", "spread"), [(0, 300, 5.0), (1, 600, 10.0),
                                                    (2, 1000, 3.0), (3, 200, 30.0)])
def test_random_lines_same_groups(seed: int, n: int, spread: float,
                                  monkeypatch: pytest.MonkeyPatch) -> None:
    lines = random_lines(seed, n, spread)
    assert assert_same_fusion(lines, monkeypatch) < n  # lines were joined: not a trivial case


@settings(max_examples=25, deadline=None)
@given(st.integers(0, 2**31 - 1), st.integers(2, 120), st.sampled_from([0.5, 2.0, 8.0]))
def test_property_same_groups(seed: int, n: int, spread: float) -> None:
    with pytest.MonkeyPatch.context() as monkeypatch:
        assert_same_fusion(random_lines(seed, n, spread), monkeypatch)


def test_duplicate_lines_same_groups(monkeypatch: pytest.MonkeyPatch) -> None:
    """Exact copies (equal lengths: the pair's orientation matters to the test) fuse alike."""
    lines = random_lines(5, 150, 4.0)
    twice = ScanLines(*(np.concatenate([getattr(lines, f), getattr(lines, f)]) for f in (
        "starts", "ends", "scans", "counts", "moments", "first", "last")))
    assert_same_fusion(twice, monkeypatch)


def test_real_log_same_groups(logs_dir: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    from romap.pipeline import load_log  # noqa: PLC0415

    lines = extract_lines(load_log(logs_dir / "corrected" / "aces-corrected.log.gz"))
    assert assert_same_fusion(lines, monkeypatch) < len(lines) // 2  # 7,370 lines -> 1,974
