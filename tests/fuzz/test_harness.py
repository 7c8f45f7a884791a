"""The fuzz harness: inputs counted by the harness, only one-line InputErrors pass, hangs and
other exceptions are failures reported with a shrunk input, a spent budget stops the run."""

from __future__ import annotations

import time

import pytest
from hypothesis import strategies as st

from romap.errors import InputError
from tests.fuzz.harness import (
    InputHangError,
    StopFuzzing,
    Target,
    run_target,
    time_limit,
)


def test_inputs_are_counted_and_one_line_input_errors_pass() -> None:
    seen: list[bytes] = []

    def feed(data: bytes) -> None:
        seen.append(data)
        if len(data) % 2:
            raise InputError("f.map", "odd length", line=3)

    tally = run_target(Target("count", st.binary(min_size=1, max_size=50), feed), 80, run_seed=0)
    assert tally.failures == []
    assert tally.inputs == len(seen) == 80
    assert 0 < tally.reader_seconds <= tally.seconds


def test_other_exceptions_fail_with_a_shrunk_input() -> None:
    def feed(data: bytes) -> None:
        if max(data, default=0) > 200:
            raise ValueError("a byte above 200")

    tally = run_target(Target("value", st.binary(max_size=40), feed), 500, run_seed=1)
    [failure] = tally.failures
    assert failure["error"] == "ValueError: a byte above 200"
    assert failure["input"] == "b'\\xc9'"  # shrunk to the one smallest failing byte


def test_a_multi_line_input_error_is_a_failure() -> None:
    def feed(_: int) -> None:
        raise InputError("f", "first\nsecond")  # InputError folds its reason: force a newline

    def feed_raw(_: int) -> None:
        err = InputError("f", "x")
        err.args = ("f: first\nsecond",)
        raise err

    assert run_target(Target("ok", st.integers(), feed), 20, run_seed=0).failures == []
    [failure] = run_target(Target("raw", st.integers(), feed_raw), 20, run_seed=0).failures
    assert failure["error"].startswith("AssertionError: InputError of more than one line")


def test_memory_errors_are_failures() -> None:
    def feed(_: int) -> None:
        raise MemoryError

    [failure] = run_target(Target("memory", st.integers(), feed), 20, run_seed=0).failures
    assert failure["error"].startswith("MemoryError")


def test_an_input_that_hangs_is_reported() -> None:
    def feed(n: int) -> None:
        if n >= 3:
            time.sleep(30)

    tally = run_target(Target("hang", st.integers(0, 5), feed), 50, run_seed=0, limit=0.2)
    [failure] = tally.failures
    assert failure["error"] == "InputHangError: no answer after 0.2 s"
    assert failure["input"] == "3"  # shrunk to the smallest input that hangs


def test_time_limit_is_cleared_after_the_input() -> None:
    with time_limit(0.5):
        pass
    time.sleep(0.7)  # no alarm left behind
    with pytest.raises(InputHangError), time_limit(0.1):
        time.sleep(2)


def test_a_spent_budget_stops_the_run_and_keeps_the_count() -> None:
    tally = run_target(Target("stop", st.integers(), lambda _: None), 10, run_seed=0)
    with pytest.raises(StopFuzzing):
        run_target(Target("stop", st.integers(), lambda _: None), 10, run_seed=0,
                   stop_at=time.monotonic() - 1, tally=tally)
    assert tally.inputs == 10
