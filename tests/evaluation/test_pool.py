"""The evaluation pool: results in task order and equal across backends and job counts; forked
workers start with the parent's modules; task errors reach the caller."""

from __future__ import annotations

import multiprocessing
import os
import sys

import pytest

from romap.evaluation import pool
from romap.evaluation.pool import default_backend, run_in_order


def square_with_pid(x: int) -> tuple[int, int]:
    return x * x, os.getpid()


def module_loaded(name: str) -> bool:
    return name in sys.modules


def fail_on_three(x: int) -> int:
    if x == 3:
        msg = f"task {x} failed"
        raise ValueError(msg)
    return x


@pytest.mark.parametrize("backend", ["fork", "loky"])
def test_results_in_order_and_equal_to_serial(backend: str) -> None:
    if backend == "fork" and "fork" not in multiprocessing.get_all_start_methods():
        pytest.skip("this platform cannot fork")
    items = list(range(12))
    serial = [r for r, _ in run_in_order(square_with_pid, items, 1)]
    parallel = list(run_in_order(square_with_pid, items, 2, backend=backend))
    assert [r for r, _ in parallel] == serial == [x * x for x in items]
    assert all(pid != os.getpid() for _, pid in parallel)


def test_forked_workers_start_with_preloaded_modules() -> None:
    if "fork" not in multiprocessing.get_all_start_methods():
        pytest.skip("this platform cannot fork")
    name = "xml.dom.minidom"
    sys.modules.pop(name, None)
    seen = list(run_in_order(module_loaded, [name, name], 2, backend="fork", preload=[name]))
    assert seen == [True, True]


@pytest.mark.parametrize("backend", ["fork", "loky"])
def test_a_failing_task_raises_in_the_caller(backend: str) -> None:
    with pytest.raises(ValueError, match="task 3 failed"):
        list(run_in_order(fail_on_three, list(range(6)), 2, backend=backend))
    assert pool._WORK is None  # a failed run leaves no state for the next


def test_backend_from_environment(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("ROMAP_POOL", "loky")
    assert default_backend() == "loky"
    monkeypatch.setenv("ROMAP_POOL", "threads")
    with pytest.raises(ValueError, match="ROMAP_POOL='threads'"):
        default_backend()
    monkeypatch.delenv("ROMAP_POOL")
    expected = "loky" if sys.platform in ("darwin", "win32") else "fork"
    assert default_backend() == expected


def test_bad_arguments() -> None:
    with pytest.raises(ValueError, match="jobs must be at least 1"):
        run_in_order(square_with_pid, [1], 0)
    with pytest.raises(ValueError, match="unknown pool backend"):
        run_in_order(square_with_pid, [1, 2], 2, backend="threads")


def test_dask_local_cluster_gives_the_serial_folds() -> None:
    pytest.importorskip("distributed")
    from romap.evaluation.cross_validation import cross_validate  # noqa: PLC0415
    from tests.evaluation.synthetic import synthetic_environments  # noqa: PLC0415
    from tests.evaluation.test_cross_validation import RandomGuesser  # noqa: PLC0415

    envs = synthetic_environments(3)
    serial = cross_validate({"rand": RandomGuesser}, envs, n_repeats=2, base_seed=5, jobs=1)
    on_dask = cross_validate({"rand": RandomGuesser}, envs, n_repeats=2, base_seed=5, jobs=2,
                             scheduler="local")
    assert [(f.fold, f.repeat, f.seed) for f in on_dask.folds] == [
        (f.fold, f.repeat, f.seed) for f in serial.folds]
    for a, b in zip(serial.folds, on_dask.folds, strict=True):
        for pa, pb in zip(a.predicted, b.predicted, strict=True):
            assert pa.tolist() == pb.tolist()
