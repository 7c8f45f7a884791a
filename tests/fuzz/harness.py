"""Run a reader's fuzz targets in process, counted, with a hang guard and shrinking on failure.

A :class:`Target` is a hypothesis strategy of inputs and a ``feed`` that gives one input to a
romap reader. :func:`run_target` calls ``feed`` once per generated input and counts the calls
itself (not hypothesis's estimate). Only :class:`romap.errors.InputError` with a one-line
message may leave a reader; anything else, an input that takes longer than ``time_limit``
seconds (:class:`InputHangError`, raised by ``SIGALRM``) or a :class:`MemoryError` under the
worker's address-space limit is a failure. For throughput the search runs without shrinking
and without a database; after a failure it is run again from the same seed, which generates the
same inputs up to the failure, now with shrinking, so that the report shows a small input.
(Replaying the failure from an in-memory database did not shrink it in hypothesis 6.173.)
"""

from __future__ import annotations

import random
import signal
import time
import traceback
import unittest
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from typing import Any

from hypothesis import HealthCheck, Phase, given, settings
from hypothesis import strategies as st

from romap.errors import InputError

#: Phases of the search (no shrink: a failure found is shrunk in a second run).
SEARCH_PHASES = (Phase.explicit, Phase.generate)
SHRINK_PHASES = (Phase.explicit, Phase.generate, Phase.shrink)


class InputHangError(Exception):
    """An input the reader did not finish within the time limit."""


class StopFuzzing(BaseException):
    """The run's wall-clock budget is spent (a BaseException: hypothesis lets it through)."""


@dataclass(frozen=True)
class Target:
    """One way to make hostile inputs for one reader: ``feed`` reads one drawn input."""

    name: str
    strategy: st.SearchStrategy[Any]
    feed: Callable[[Any], None]


@dataclass
class Tally:
    """What one target did: inputs fed, seconds inside the reader, failures (shrunk)."""

    inputs: int = 0
    reader_seconds: float = 0.0
    seconds: float = 0.0
    failures: list[dict[str, str]] = field(default_factory=list)
    last: Any = None  # the input fed last (after a shrink: the smallest failing one)


def one_line(err: InputError) -> None:
    """The contract of every reader's error: one line (the CLI prints it as it is)."""
    if "\n" in str(err) or "\r" in str(err):
        raise AssertionError(f"InputError of more than one line: {str(err)!r}")


@contextmanager
def time_limit(seconds: float) -> Iterator[None]:
    """Raise :class:`InputHangError` in the calling thread after ``seconds`` (0: no limit)."""
    if seconds <= 0:
        yield
        return

    def expire(signum: int, frame: object) -> None:
        raise InputHangError(f"no answer after {seconds:g} s")

    previous = signal.signal(signal.SIGALRM, expire)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


def _guarded(target: Target, tally: Tally, limit: float,
             stop_at: float | None) -> Callable[[Any], None]:
    def test(value: Any) -> None:
        if stop_at is not None and time.monotonic() > stop_at:
            raise StopFuzzing
        tally.inputs += 1
        tally.last = value
        start = time.perf_counter()
        try:
            with time_limit(limit):
                target.feed(value)
        except InputError as err:
            one_line(err)
        finally:
            tally.reader_seconds += time.perf_counter() - start
    return test


def _failure(target: Target, err: BaseException, value: Any) -> dict[str, str]:
    notes = "\n".join(getattr(err, "__notes__", []))
    frames = traceback.extract_tb(err.__traceback__)
    where = next((f"{f.filename}:{f.lineno} in {f.name}" for f in reversed(frames)
                  if "/romap/" in f.filename), "")
    return {"target": target.name, "error": f"{type(err).__name__}: {err}"[:2000],
            "where": where, "example": notes[:4000], "input": repr(value)[:4000]}


def run_target(target: Target, examples: int, *, run_seed: int, limit: float = 10.0,
               stop_at: float | None = None, tally: Tally | None = None) -> Tally:
    """Feed ``examples`` generated inputs (hypothesis seed ``run_seed``) to ``target``.

    Raises :class:`StopFuzzing` when ``stop_at`` (``time.monotonic()``) passes; a failure is
    recorded in the tally (after shrinking), not raised.
    """
    tally = tally if tally is not None else Tally()
    base = settings(max_examples=examples, deadline=None, database=None, phases=SEARCH_PHASES,
                    suppress_health_check=list(HealthCheck), print_blob=False)
    start = time.perf_counter()
    random.seed(run_seed)  # hypothesis seeds its search from the random module
    try:
        base(given(target.strategy)(_guarded(target, tally, limit, stop_at)))()
    except Exception as first:  # any failure: shrink it, then report it
        found: BaseException = first
        shrink = settings(base, phases=SHRINK_PHASES)
        counted = Tally()  # the same inputs again: not new generated inputs
        random.seed(run_seed)
        try:
            shrink(given(target.strategy)(_guarded(target, counted, limit, None)))()
        except unittest.SkipTest:
            counted.last = tally.last
        except Exception as small:
            found = small
        tally.failures.append(_failure(target, found, counted.last))
    finally:
        tally.seconds += time.perf_counter() - start
    return tally
