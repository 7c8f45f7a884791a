"""The one line printed while the kernel compiles (cold cache), and only then."""

from __future__ import annotations

import time

import numpy as np
import pytest

from romap.inference import kernel


class _SlowDispatcher:
    """Stands in for the numba dispatcher: no signatures yet, compiling takes a while."""

    def __init__(self, signatures: list) -> None:
        self.signatures = signatures
        self.calls: list[int] = []

    def __call__(self, *args) -> None:
        self.calls.append(len(args[1]))
        time.sleep(0.3)


def _args() -> tuple:
    labels = np.zeros(3, dtype=np.int64)
    return (labels, np.zeros((5, 3)), *([None] * 21), np.zeros((5, 3), np.int8),
            np.zeros((5, 23)))


@pytest.mark.parametrize(("setting", "compiled", "printed"),
                         [("1", False, True), ("0", False, False), ("1", True, False)])
def test_notice_only_while_compiling(monkeypatch, capsys, setting, compiled, printed) -> None:
    fake = _SlowDispatcher(["sig"] if compiled else [])
    monkeypatch.setattr(kernel, "run_sweeps", fake)
    monkeypatch.setattr(kernel, "NOTICE_AFTER_S", 0.05)
    monkeypatch.setenv("ROMAP_COMPILE_NOTICE", setting)
    args = _args()
    kernel.ensure_compiled(args)
    err = capsys.readouterr().err
    assert (err == kernel.COMPILE_NOTICE + "\n") is printed
    assert fake.calls == ([] if compiled else [0])  # compiled with zero sweeps
    assert not args[0].any()  # the caller's labels untouched
