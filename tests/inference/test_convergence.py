"""Split R-hat of label indicators against a textbook computation on explicit 0/1 series."""

from __future__ import annotations

import numpy as np
import pytest

from romap.inference.convergence import RHAT_THRESHOLD, convergence_message, split_rhat


def textbook_rhat(series: np.ndarray) -> float:
    """Split R-hat (BDA3 11.4) of (M, T) draws, T even: halves as chains, W and B/n."""
    m, t = series.shape
    halves = series.reshape(m * 2, t // 2)
    n = t // 2
    w = halves.var(axis=1, ddof=1).mean()
    b_over_n = halves.mean(axis=1).var(ddof=1)
    return float(np.sqrt(((n - 1) / n * w + b_over_n) / w))


def half_counts_of(labels: np.ndarray) -> np.ndarray:
    """(2M, N, 3) label counts per half-chain of (M, T, N) label traces."""
    m, t, n = labels.shape
    halves = labels.reshape(m * 2, t // 2, n)
    return np.stack([(halves == lab).sum(axis=1) for lab in range(3)], axis=-1)


def test_split_rhat_matches_the_textbook_formula() -> None:
    rng = np.random.default_rng(0)
    labels = rng.integers(0, 3, size=(4, 60, 5))
    labels[2, :, 1] = rng.choice(3, size=60, p=[0.8, 0.1, 0.1])  # one chain elsewhere
    got = split_rhat(half_counts_of(labels), 30)
    for k in range(5):
        expected = max(textbook_rhat((labels[:, :, k] == lab).astype(float)) for lab in range(3))
        assert got[k] == pytest.approx(expected, rel=1e-12)


def test_constant_chains() -> None:
    agree = np.zeros((4, 10, 1), dtype=int)
    assert split_rhat(half_counts_of(agree), 5)[0] == 1.0
    disagree = agree.copy()
    disagree[1] = 2
    assert split_rhat(half_counts_of(disagree), 5)[0] == np.inf
    assert convergence_message(np.array([1.0, np.inf]), "hallway 3").startswith("hallway 3: ")
    assert convergence_message(np.array([1.0, RHAT_THRESHOLD])) is None


def test_too_few_draws_compare_nothing() -> None:
    assert split_rhat(np.zeros((2, 3, 3)), 1).tolist() == [1.0, 1.0, 1.0]


def test_many_failed_checks_print_one_line_few_print_one_each(capsys) -> None:
    """Up to MAX_CONVERGENCE_LINES units get a line each; more are summed up in one line."""
    from romap.inference.convergence import (  # noqa: PLC0415
        MAX_CONVERGENCE_LINES,
        convergence_notes,
        warn_if_unconverged,
    )

    bad = np.array([1.0, np.inf, 2.0])  # 2 of 3 segments fail
    with convergence_notes("map"):
        for r in range(MAX_CONVERGENCE_LINES):
            warn_if_unconverged(bad, f"room R{r}")
    lines = capsys.readouterr().err.splitlines()
    assert len(lines) == MAX_CONVERGENCE_LINES
    assert lines[0].startswith("romap map: warning: room R0: Gibbs chains disagree on 2 of 3")
    with convergence_notes("map"):
        for r in range(8):
            warn_if_unconverged(bad[: 2 + (r == 5)], f"room R{r}")
    (line,) = capsys.readouterr().err.splitlines()
    assert line.startswith("romap map: warning: Gibbs chains disagree in 8 labelling units on "
                           "9 of 17 of their segments")
    assert "room R5 (2 of 3)" in line.split("most: ")[1].split(",")[0]
    assert "and 3 more" in line
