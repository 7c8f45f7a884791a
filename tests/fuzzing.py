"""Fuzz-test sizes from the hypothesis profile: ``ci`` (default, every run) or ``nightly``.

``HYPOTHESIS_PROFILE=nightly pytest tests/io`` runs every reader's fuzz tests with
:data:`NIGHTLY_EXAMPLES` examples per test instead of :data:`CI_EXAMPLES`; the counted nightly
run, every reader to :data:`NIGHTLY_EXAMPLES` inputs with hang and memory guards, is
``benchmarks/fuzz_nightly.py`` over the targets of ``tests/fuzz`` (``docs/robustness.md``).
A test's ``share`` scales the profile's size for readers whose single example is slow (a ROS
bag is written per example).
``ROMAP_FUZZ_SCALE`` (default 1) scales every test's size once more, to fit a run of a profile
into a CPU budget (``ROMAP_FUZZ_SCALE=0.1`` runs a tenth of it).
"""

from __future__ import annotations

import atexit
import os
import shutil
import tempfile
from pathlib import Path

from hypothesis import HealthCheck, Phase, settings

CI_EXAMPLES = 100
NIGHTLY_EXAMPLES = 100_000
settings.register_profile("ci", max_examples=CI_EXAMPLES, deadline=None)
# Throughput: no example database, no shrinking (a failure prints its seed and blob: rerun that
# test with the dev profile to shrink it; benchmarks/fuzz_nightly.py shrinks by itself).
settings.register_profile("nightly", max_examples=NIGHTLY_EXAMPLES, deadline=None,
                          database=None, phases=(Phase.explicit, Phase.generate),
                          print_blob=True)
settings.register_profile("dev", max_examples=1000, deadline=None)  # a quick deeper look
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci"))


SCALE = float(os.environ.get("ROMAP_FUZZ_SCALE", "1"))


def fuzz(share: float = 1.0) -> settings:
    """Settings of a fuzz test: the profile's example count times ``share`` and the scale
    (at least 10)."""
    return settings(max_examples=max(10, round(settings.default.max_examples * share * SCALE)),
                    deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])


_SCRATCH: list[Path] = []


def scratch_file(name: str) -> Path:
    """A path in one scratch folder per test process (removed at exit): fuzz tests rewrite the
    same file for every example instead of making a temporary folder each time."""
    if not _SCRATCH:
        _SCRATCH.append(Path(tempfile.mkdtemp(prefix="romap-fuzz-")))
        atexit.register(shutil.rmtree, _SCRATCH[0], True)
    return _SCRATCH[0] / name
