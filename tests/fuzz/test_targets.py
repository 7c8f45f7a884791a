"""Every reader's nightly fuzz targets, run small in CI: each draws inputs and reads them with
only one-line InputErrors (the nightly run, benchmarks/fuzz_nightly.py, runs them at size)."""

from __future__ import annotations

from pathlib import Path

import pytest
from hypothesis import settings

from tests.fuzz.harness import run_target
from tests.fuzz.targets import readers
from tests.fuzzing import SCALE

SLOW = {"ros1-bag", "ros2-bag"}  # a bag is opened per input: tens of milliseconds
EVERY_READER = [".map", ".json", ".csv", "tum", "world", "truth", "model", "carmen", "grid",
                "ros1-bag", "ros2-bag"]


def test_every_reader_has_targets() -> None:
    assert list(readers()) == EVERY_READER


@pytest.mark.parametrize("name", EVERY_READER)
def test_targets_read_hostile_inputs(name: str, tmp_path: Path) -> None:
    if name in SLOW:
        pytest.importorskip("rosbags")
    share = 0.05 if name in SLOW else 0.2  # ci: 5 or 20 inputs per target
    examples = max(5, round(settings.default.max_examples * share * SCALE))
    targets = readers()[name](tmp_path)
    assert len(targets) >= 2
    for target in targets:
        tally = run_target(target, examples, run_seed=0, limit=60)
        assert tally.failures == [], tally.failures[0]
        assert tally.inputs == examples, target.name
