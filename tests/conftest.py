"""Shared fixtures: the public data in ``../shared`` beside the repository, skipped when absent."""

from __future__ import annotations

from pathlib import Path

import pytest

import tests.fuzzing  # noqa: F401  (registers and loads the hypothesis profile)

REPO_ROOT = Path(__file__).resolve().parents[1]
SHARED = REPO_ROOT.parent / "shared"
SEGMENTS_DIR = SHARED / "data" / "radish-segments"
LOGS_DIR = SHARED / "data" / "radish-logs"
ENVIRONMENTS = ("a", "l", "n", "u")


@pytest.fixture(scope="session")
def segments_dir() -> Path:
    """The folder of the paper's labelled maps; skips the test when it is not there."""
    if not (SEGMENTS_DIR / "a.map").is_file():
        pytest.skip(f"shared data not found at {SEGMENTS_DIR} (expected ../shared beside the repo)")
    return SEGMENTS_DIR


@pytest.fixture(scope="session")
def logs_dir() -> Path:
    """The folder of the shared CARMEN logs; skips the test when it is not there."""
    if not (LOGS_DIR / "corrected").is_dir():
        pytest.skip(f"shared logs not found at {LOGS_DIR} (expected ../shared beside the repo)")
    return LOGS_DIR
