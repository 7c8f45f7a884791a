"""``romap batch``: every log in its own folder as ``romap map`` writes it, a summary, bad and
killed logs reported (never lost), ``--resume``; on the local pool and a Dask LocalCluster."""

from __future__ import annotations

import json
import os
import shutil
from pathlib import Path

import pytest

from romap.batch import LogJob, output_names, run_batch
from romap.batch.job import map_one
from romap.batch.schedulers import WORKER_DIED
from romap.cli import main
from tests.commands.test_extract import carmen_log  # noqa: F401  (fixture)


@pytest.fixture
def three_logs(carmen_log, tmp_path) -> list[str]:  # noqa: F811
    """Three small logs, two of them with the same file name in different folders."""
    paths = []
    for folder, name in (("x", "corridor.log.gz"), ("y", "corridor.log.gz"), ("z", "c2.log.gz")):
        (tmp_path / folder).mkdir()
        paths.append(str(shutil.copy(carmen_log, tmp_path / folder / name)))
    return paths


def killing_task(job: LogJob) -> dict:
    """Map the log, but kill the worker process for logs named ``kill*`` (always) and
    ``flaky*`` (the first time only, remembered by a marker file)."""
    name = Path(job.log).name
    marker = Path(job.log + ".tried")
    if name.startswith("kill") or (name.startswith("flaky") and not marker.exists()):
        marker.touch()
        os._exit(3)
    return map_one(job)


def test_output_names_are_distinct() -> None:
    assert output_names(["a/run.log", "b/run.log", "c/x.carmen.log.gz", "d/bag/"]) == [
        "run", "run-2", "x", "bag"]


def test_local_pool_maps_like_romap_map_and_reports_a_bad_log(three_logs, tmp_path,
                                                              capsys) -> None:
    bad = tmp_path / "notes.log"
    bad.write_text("this is not a robot log\n")
    out = tmp_path / "out"
    status = main(["batch", *three_logs, str(bad), "--out", str(out), "--jobs", "2", "-q",
                   "--pictures", "none"])
    assert status == 1
    assert "romap batch: failed:" in capsys.readouterr().err
    summary = json.loads((out / "summary.json").read_text())
    entries = summary["logs"]
    assert [e["folder"] for e in entries] == ["corridor", "corridor-2", "c2", "notes"]
    assert [e["status"] for e in entries] == ["ok", "ok", "ok", "failed"]
    assert str(bad) in entries[3]["error"] and "\n" not in entries[3]["error"]
    assert all(e["segments"] > 0 and e["scans"] > 0 for e in entries[:3])
    assert (out / "summary.csv").read_text().splitlines()[0].startswith("log,folder,status")
    for log, entry in zip(three_logs, entries, strict=False):
        alone = tmp_path / f"alone-{entry['folder']}"
        assert main(["map", log, "--out", str(alone), "-q", "--pictures", "none"]) == 0
        assert (out / entry["folder"] / "map.json").read_bytes() == (
            alone / "map.json").read_bytes()


def test_resume_skips_completed_logs(three_logs, tmp_path) -> None:
    out = tmp_path / "out"
    template = LogJob("", "", pictures="none")
    first = run_batch(three_logs[:2], out, template=template)
    assert [r["status"] for r in first] == ["ok", "ok"]

    def only_new(job: LogJob) -> dict:
        assert Path(job.out_dir).name == "c2", f"{job.log} was mapped again"
        return map_one(job)

    second = run_batch(three_logs, out, template=template, resume=True, task=only_new)
    assert [r.get("resumed", False) for r in second] == [True, True, False]
    assert all(r["status"] == "ok" for r in second)


def test_local_pool_retries_a_killed_worker_and_reports_one_that_keeps_dying(
        three_logs, tmp_path) -> None:
    flaky = Path(three_logs[0]).with_name("flaky.log.gz")
    kill = Path(three_logs[1]).with_name("kill.log.gz")
    shutil.copy(three_logs[0], flaky)
    shutil.copy(three_logs[1], kill)
    logs = [str(flaky), str(kill), three_logs[2]]
    records = run_batch(logs, tmp_path / "out", jobs=2, template=LogJob("", "", pictures="none"),
                        task=killing_task)
    assert [r["status"] for r in records] == ["ok", "failed", "ok"]
    assert WORKER_DIED.format(tries=2) in records[1]["error"]


def test_dask_local_cluster_matches_the_local_pool(three_logs, tmp_path) -> None:
    pytest.importorskip("distributed")
    import dask  # noqa: PLC0415

    flaky = Path(three_logs[0]).with_name("flaky.log.gz")
    shutil.copy(three_logs[0], flaky)
    logs = [*three_logs, str(flaky)]
    template = LogJob("", "", pictures="none")
    with dask.config.set({"distributed.scheduler.allowed-failures": 2}):
        on_dask = run_batch(logs, tmp_path / "dask", scheduler="local", jobs=2,
                            template=template, task=killing_task)
    serial = run_batch(three_logs, tmp_path / "serial", template=template)
    assert [r["status"] for r in on_dask] == ["ok"] * 4  # the flaky log was retried
    for a, b in zip(on_dask, serial, strict=False):
        assert (tmp_path / "dask" / a["folder"] / "map.json").read_bytes() == (
            tmp_path / "serial" / b["folder"] / "map.json").read_bytes()
        assert (a["segments"], a["scans"]) == (b["segments"], b["scans"])


def test_no_logs_and_missing_dask_are_one_line_errors(tmp_path, capsys, monkeypatch) -> None:
    assert main(["batch", "--out", str(tmp_path / "o")]) == 1
    assert "no logs given" in capsys.readouterr().err
    import builtins  # noqa: PLC0415

    real_import = builtins.__import__

    def no_dask(name, *args, **kwargs):
        if name.startswith(("dask", "distributed")):
            raise ImportError(name)
        return real_import(name, *args, **kwargs)

    monkeypatch.setattr(builtins, "__import__", no_dask)
    log = tmp_path / "a.log"
    log.write_text("x\n")
    assert main(["batch", str(log), "--out", str(tmp_path / "o"), "--scheduler", "local"]) == 1
    assert "pip install 'romap[dask]'" in capsys.readouterr().err
