"""End to end through ``python -m romap``: hostile files give exit status 0 or 1, and on 1 one
line ``romap VERB: error: FILE...`` and no traceback (the CLI's error wrapping, which the
in-process fuzz targets do not reach). A handful of inputs per verb: each is a subprocess."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings

from tests.fuzz.harness import Target
from tests.fuzz.targets import readers

ROOT = Path(__file__).resolve().parents[2]
FEW = settings(max_examples=max(3, round(settings.default.max_examples * 0.01)), deadline=None,
               suppress_health_check=list(HealthCheck))
CASES = [  # (reader, target index, file name, command line with {file} and {out})
    (".map", 0, "m.map", ["stats", "{file}"]),
    (".json", 0, "m.json", ["convert", "{file}", "{out}/c.csv"]),
    ("carmen", 0, "robot.log", ["extract", "{file}", "--out", "{out}/x.json"]),
    ("world", 0, "w.json", ["simulate", "--world", "{file}", "--out", "{out}/sim", "-q"]),
    ("grid", 2, "fuzz.pgm", ["extract", "{file}", "--resolution", "0.05", "--out",
                             "{out}/g.json"]),
]


def _run(args: list[str]) -> subprocess.CompletedProcess[str]:
    env = {**os.environ, "PYTHONPATH": str(ROOT / "src")}
    return subprocess.run([sys.executable, "-m", "romap", *args], capture_output=True, text=True,
                          env=env, timeout=300, check=False)


@pytest.mark.parametrize(("reader", "index", "name", "command"), CASES,
                         ids=[c[0] for c in CASES])
def test_cli_gives_one_line_errors(tmp_path: Path, reader: str, index: int, name: str,
                                   command: list[str]) -> None:
    target: Target = readers()[reader](tmp_path)[index]
    path = tmp_path / name
    out = tmp_path / "out"
    out.mkdir()

    @FEW
    @given(target.strategy)
    def check(data: bytes) -> None:
        path.write_bytes(data)
        done = _run([part.format(file=path, out=out) for part in command])
        assert "Traceback" not in done.stderr, done.stderr
        assert done.returncode in (0, 1), done.stderr
        if done.returncode == 1:
            errors = [line for line in done.stderr.splitlines() if ": error: " in line]
            assert len(errors) == 1 and errors[0].startswith(f"romap {command[0]}: error: ")
            assert str(path) in errors[0] or name in errors[0], errors[0]

    check()
