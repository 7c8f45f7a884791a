"""``romap batch --scheduler local``: a Dask LocalCluster of two workers."""

from __future__ import annotations

import builtins
from pathlib import Path

import pytest

from romap.batch import run_batch
from romap.cli import main
from tests.batch import helpers

distributed = pytest.importorskip("distributed", reason="Dask (romap[dask]) is not installed")
dask = pytest.importorskip("dask")


@pytest.fixture(scope="module")
def sim_logs(tmp_path_factory: pytest.TempPathFactory) -> list[Path]:
    base = tmp_path_factory.mktemp("logs")
    return [helpers.write_sim_log(base / f"s{seed}", seed) for seed in (2, 3, 4)]


def test_local_cluster_gives_the_same_maps_as_one_at_a_time(sim_logs, tmp_path) -> None:
    bad = tmp_path / "bad.log"
    bad.write_text("FLASER 3 1 2\n")
    logs = [*map(str, sim_logs), str(bad)]
    on_dask = run_batch(logs, tmp_path / "dask", scheduler="local", jobs=2)
    serial = run_batch(logs[:3], tmp_path / "serial")
    assert [o.status for o in on_dask.outcomes] == ["ok", "ok", "ok", "failed"]
    assert on_dask.outcomes[3].error and "bad.log" in on_dask.outcomes[3].error
    for a, b in zip(on_dask.outcomes[:3], serial.outcomes, strict=True):
        assert (Path(a.out_dir) / "map.json").read_bytes() == \
            (Path(b.out_dir) / "map.json").read_bytes()
        assert a.segments == b.segments and a.scans == b.scans


def test_killed_workers_retry_then_report(tmp_path) -> None:
    logs = []
    for name in ("a.log", "flaky.log", "kill.log"):
        (tmp_path / name).write_text("x")
        logs.append(str(tmp_path / name))
    with dask.config.set({"distributed.scheduler.allowed-failures": 1}):
        flaky = run_batch(logs[:2], tmp_path / "o1", scheduler="local", jobs=2,
                          task_fn=helpers.kill_once)
        assert [o.status for o in flaky.outcomes] == ["ok", "ok"]  # retried on a new worker
        killed = run_batch([logs[0], logs[2]], tmp_path / "o2", scheduler="local", jobs=2,
                           task_fn=helpers.kill_for_kill_logs)
    assert [o.status for o in killed.outcomes] == ["ok", "failed"]
    assert "Dask workers died" in killed.outcomes[1].error


def test_unreachable_scheduler_is_one_line(tmp_path, capsys) -> None:
    (tmp_path / "a.log").write_text("x")
    status = main(["batch", str(tmp_path / "a.log"), "--out", str(tmp_path / "o"),
                   "--scheduler", "tcp://127.0.0.1:9", "-q"])
    assert status == 1
    err = capsys.readouterr().err
    assert "cannot connect to the Dask scheduler" in err and len(err.splitlines()) == 1


def test_missing_dask_names_the_install_command(tmp_path, monkeypatch, capsys) -> None:
    real_import = builtins.__import__

    def no_distributed(name, *args, **kwargs):
        if name == "distributed":
            raise ImportError("No module named 'distributed'")
        return real_import(name, *args, **kwargs)

    monkeypatch.setattr(builtins, "__import__", no_distributed)
    (tmp_path / "a.log").write_text("x")
    assert main(["batch", str(tmp_path / "a.log"), "--out", str(tmp_path / "o"),
                 "--scheduler", "local", "-q"]) == 1
    assert "pip install 'romap[dask]'" in capsys.readouterr().err
