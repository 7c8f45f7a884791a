"""``romap batch`` on the local pool: identical maps, failures reported, resume, dying workers."""

from __future__ import annotations

import json
import os
from pathlib import Path

import pytest

from romap.batch import run_batch
from romap.cli import main
from romap.pipeline import map_log
from tests.batch import helpers


@pytest.fixture(scope="module")
def sim_logs(tmp_path_factory: pytest.TempPathFactory) -> list[Path]:
    base = tmp_path_factory.mktemp("logs")
    return [helpers.write_sim_log(base / f"s{seed}", seed) for seed in (0, 1)]


def test_batch_maps_like_romap_map_and_reports_a_bad_log(sim_logs, tmp_path, capsys) -> None:
    bad = tmp_path / "notes.log"
    bad.write_text("this is not a robot log\n")
    out = tmp_path / "out"
    status = main(["batch", *map(str, sim_logs), str(bad), "--out", str(out), "-q"])
    assert status == 1
    err = capsys.readouterr().err.splitlines()
    assert len(err) == 1 and err[0].startswith("romap batch: failed: ") and "notes.log" in err[0]
    summary = json.loads((out / "summary.json").read_text())
    assert [e["status"] for e in summary["logs"]] == ["ok", "ok", "failed"]
    assert summary["logs_failed"] == 1 and "no laser message" in summary["logs"][2]["error"]
    assert [Path(e["out_dir"]).name for e in summary["logs"]] == ["scans", "scans-2", "notes"]
    assert not (out / "notes").exists()  # a failed log leaves no empty folder
    first = summary["logs"][0]
    assert first["scans"] > 0 and first["segments"] > 0 and 0 < first["labelled_share"] <= 1
    csv_rows = (out / "summary.csv").read_text().splitlines()
    assert len(csv_rows) == 4 and csv_rows[0].startswith("log,out_dir,status,error")
    # identical to mapping the same log alone, as `romap map` does
    alone = map_log(str(sim_logs[0]), tmp_path / "alone")
    assert (out / "scans" / "map.json").read_bytes() == alone.map_path.read_bytes()
    assert sorted(p.name for p in (out / "scans").iterdir()) == sorted(
        [*(p.name for p in (tmp_path / "alone").iterdir()), "batch-entry.json"])


def test_resume_skips_complete_logs_and_redoes_changed_ones(sim_logs, tmp_path) -> None:
    out = tmp_path / "out"
    first = run_batch([str(sim_logs[0])], out, task_fn=helpers.quick_ok)
    assert first.failed == 0
    # quick_ok writes no map.json: not complete, so it is mapped again
    again = run_batch([str(sim_logs[0])], out, resume=True, task_fn=helpers.quick_ok)
    assert not again.outcomes[0].resumed
    real = run_batch([str(sim_logs[0])], out)
    assert real.failed == 0
    resumed = run_batch([str(sim_logs[0])], out, resume=True, task_fn=helpers.refuse)
    assert resumed.outcomes[0].resumed and resumed.outcomes[0].status == "ok"
    stat = sim_logs[0].stat()
    os.utime(sim_logs[0], ns=(stat.st_atime_ns, stat.st_mtime_ns + 10**9))
    with pytest.raises(AssertionError, match="mapped again"):
        run_batch([str(sim_logs[0])], out, resume=True, task_fn=helpers.refuse)


def test_a_worker_that_dies_fails_only_its_log(tmp_path) -> None:
    logs = []
    for name in ("a.log", "kill.log", "b.log", "c.log"):
        (tmp_path / name).write_text("x")
        logs.append(str(tmp_path / name))
    result = run_batch(logs, tmp_path / "out", jobs=2, task_fn=helpers.kill_for_kill_logs)
    assert [o.status for o in result.outcomes] == ["ok", "failed", "ok", "ok"]
    assert "worker process died" in result.outcomes[1].error


def test_list_file_and_bad_arguments(sim_logs, tmp_path, capsys) -> None:
    listing = tmp_path / "logs.txt"
    listing.write_text(f"# two logs\n\n{sim_logs[0]}\n")
    assert main(["batch", "--list", str(listing), "--out", str(tmp_path / "o"), "-q"]) == 0
    assert (tmp_path / "o" / "scans" / "map.json").is_file()
    (tmp_path / "empty.txt").write_text("# nothing\n")
    assert main(["batch", "--list", str(tmp_path / "empty.txt"), "--out", str(tmp_path)]) == 1
    assert "names no logs" in capsys.readouterr().err
    assert main(["batch", "--out", str(tmp_path / "o2")]) == 1
    assert "no logs given" in capsys.readouterr().err
    assert main(["batch", str(sim_logs[0]), "--out", str(tmp_path / "o3"), "--model",
                 str(tmp_path / "missing.json")]) == 1
    assert "missing.json" in capsys.readouterr().err
    assert not (tmp_path / "o3" / "scans").exists()
