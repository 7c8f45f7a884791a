"""``romap view`` as a user runs it: a subprocess serving the page, stopped by Ctrl-C."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import urllib.request
from pathlib import Path

import pytest

from romap.cli import main
from tests.view.conftest import labelled_map

REPO = Path(__file__).resolve().parents[2]


def _ignore_sigint() -> None:
    signal.signal(signal.SIGINT, signal.SIG_IGN)


@pytest.mark.parametrize("inherited", ["default", "ignored"])
def test_view_serves_and_stops_cleanly(tmp_path: Path, inherited: str) -> None:
    """Ctrl-C stops the viewer, also when it was started with SIGINT ignored (as a shell's
    background job is): an ignored SIGINT is inherited across exec."""
    path = labelled_map(tmp_path / "mine.json")
    env = {**os.environ, "PYTHONPATH": str(REPO / "src")}
    before = _ignore_sigint if inherited == "ignored" else None
    proc = subprocess.Popen([sys.executable, "-m", "romap", "view", str(path), "--no-browser"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env,
                            preexec_fn=before)  # noqa: PLW1509 - only sets one signal
    try:
        first = proc.stderr.readline()  # type: ignore[union-attr]
        assert "serving" in first and "http://127.0.0.1:" in first, first
        url = first.split(" at ")[1].split()[0]
        with urllib.request.urlopen(url + "api/map", timeout=20) as reply:
            assert len(json.load(reply)["segments"]) > 0
        proc.send_signal(signal.SIGINT)
        out, _ = proc.communicate(timeout=30)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    assert proc.returncode == 0
    assert "stopped; no changes saved" in out


def test_view_bad_input(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    (tmp_path / "m.map").write_text("L0_0:  (0,0) -- (1,0) W\n")
    assert main(["view", str(tmp_path / "m.map"), "--no-browser"]) == 1
    err = capsys.readouterr().err
    assert "m.map" in err and "romap JSON" in err and err.count("\n") == 1
    (tmp_path / "bad.json").write_text("{\"format\": \"romap-map\"\n")
    assert main(["view", str(tmp_path / "bad.json"), "--no-browser"]) == 1
    err = capsys.readouterr().err
    assert "bad.json:" in err and err.count("\n") == 1
    path = labelled_map(tmp_path / "ok.json")
    assert main(["view", str(path), "--port", "70000", "--no-browser"]) == 1
    assert "--port must be in 0..65535" in capsys.readouterr().err
