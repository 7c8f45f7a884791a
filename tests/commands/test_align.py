"""``romap align`` end to end on (the start of) a shared raw log, ``--align`` and the
misalignment score on ``romap extract``, and bad input."""

from __future__ import annotations

import json
import sys
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from romap.cli import main
from romap.io.carmen_writer import write_carmen
from romap.io.logs import read_log
from romap.io.trajectory import read_tum

pytest.importorskip("small_gicp")
pytest.importorskip("gtsam")

#: Scans of the raw log used (its first 40 m or so), so that the test stays short.
SCANS = 500


@pytest.fixture(scope="module")
def raw_prefix(logs_dir: Path, tmp_path_factory: pytest.TempPathFactory) -> Path:
    log = read_log(logs_dir / "raw" / "fr101.carmen.log.gz")
    part = replace(log.subset(slice(0, SCANS)), odometry=np.zeros((0, 4)))
    path = tmp_path_factory.mktemp("raw") / "fr101-start.log.gz"
    write_carmen(part, path)
    return path


def test_align_writes_a_log_a_trajectory_and_a_picture(raw_prefix: Path, tmp_path: Path,
                                                       capsys: pytest.CaptureFixture) -> None:
    out, tum, png = tmp_path / "aligned.log.gz", tmp_path / "traj.tum", tmp_path / "align.png"
    assert main(["align", str(raw_prefix), "--out", str(out), "--trajectory", str(tum),
                 "--plot", str(png)]) == 0
    summary = capsys.readouterr().out
    assert f"{SCANS} scans, loop closures:" in summary and "alignment score" in summary
    before, after = read_log(raw_prefix), read_log(out)
    assert len(after) == len(before)
    np.testing.assert_allclose(after.times, before.times, atol=1e-6)
    np.testing.assert_allclose(after.beam_ranges, before.beam_ranges, atol=5e-4, equal_nan=True)
    assert not np.allclose(after.laser_poses, before.laser_poses, atol=1e-3)
    trajectory = read_tum(tum)
    assert len(trajectory) == len(before)
    np.testing.assert_allclose(trajectory[:, 0], before.times, atol=1e-6)
    np.testing.assert_allclose(trajectory[:, 1:3], after.robot_poses[:, :2], atol=1e-5)
    assert png.stat().st_size > 10_000
    score_before, score_after = (float(v) for v in
                                 summary.split("alignment score ")[1].split(" -> ")[:2])
    assert score_after >= score_before


def test_extract_align_writes_the_score_into_the_map(raw_prefix: Path, tmp_path: Path,
                                                     capsys: pytest.CaptureFixture) -> None:
    out = tmp_path / "map.json"
    assert main(["extract", str(raw_prefix), "--align", "--out", str(out), "-q"]) == 0
    doc = json.loads(out.read_text())
    assert 0.0 <= doc["misalignment_score"] <= 1.0


def test_a_missing_extra_is_one_line_naming_the_install(raw_prefix: Path, tmp_path: Path,
                                                        capsys: pytest.CaptureFixture,
                                                        monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setitem(sys.modules, "small_gicp", None)  # as if not installed
    assert main(["align", str(raw_prefix), "--out", str(tmp_path / "a.log"), "-q"]) == 1
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and "pip install 'romap[slam]'" in err
    assert not (tmp_path / "a.log").exists()


def test_a_bad_picture_name_fails_before_any_work(tmp_path: Path,
                                                  capsys: pytest.CaptureFixture) -> None:
    missing = tmp_path / "never-read.log"
    assert main(["align", str(missing), "--out", str(tmp_path / "a.log"), "--plot",
                 str(tmp_path / "p.jpeg"), "-q"]) == 1
    err = capsys.readouterr().err.strip()
    assert err.startswith("romap align: error:") and "p.jpeg" in err


def test_a_one_scan_log_is_one_line(raw_prefix: Path, tmp_path: Path,
                                    capsys: pytest.CaptureFixture) -> None:
    log = read_log(raw_prefix)
    one = replace(log.subset(slice(0, 1)), odometry=np.zeros((0, 4)))
    path = tmp_path / "one.log"
    write_carmen(one, path)
    assert main(["align", str(path), "--out", str(tmp_path / "a.log"), "-q"]) == 1
    err = capsys.readouterr().err.strip()
    assert "one scan" in err and "\n" not in err and str(path) in err
    assert not (tmp_path / "a.log").exists()


def test_extract_warns_on_a_misaligned_log_and_not_on_a_clean_one(
        tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    from romap.align.drift import DriftParams, drift_log  # noqa: PLC0415
    from tests.align.simulated import clean_log  # noqa: PLC0415

    clean = clean_log()
    drifted = drift_log(clean, DriftParams(scale_error=0.05, heading_bias=np.radians(6.0),
                                           seed=1))
    for name, log, warned in (("clean", clean, False), ("drifted", drifted, True)):
        path = tmp_path / f"{name}.log"
        write_carmen(log, path)
        out = tmp_path / f"{name}.json"
        assert main(["extract", str(path), "--out", str(out), "-q"]) == 0
        err = capsys.readouterr().err
        lines = [ln for ln in err.splitlines() if "warning:" in ln]
        assert bool(lines) == warned, err
        if warned:
            assert lines[0].startswith("romap extract: warning:") and "--align" in lines[0]
        assert "misalignment_score" in json.loads(out.read_text())
