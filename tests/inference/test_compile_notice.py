"""The one line printed while the kernel compiles (cold cache), and only then."""

from __future__ import annotations

import time

import numpy as np
import pytest

from romap.inference import kernel


class _Overloads:
    """The dispatcher's overloads: holds every signature or none."""

    def __init__(self, compiled: bool) -> None:
        self.compiled = compiled

    def __contains__(self, sig: object) -> bool:
        return self.compiled


class _SlowDispatcher:
    """Stands in for the numba dispatcher: compiled already or not, compiling takes a while;
    nothing in its (missing) disk cache."""

    def __init__(self, compiled: bool) -> None:
        self.overloads = _Overloads(compiled)
        self.calls: list[int] = []
        self._cache = None  # a lookup on disk fails: load_cached falls back

    @staticmethod
    def typeof_pyval(value: object) -> type:
        return type(value)

    def __call__(self, *args) -> None:
        self.calls.append(len(args[1]))
        time.sleep(0.3)


def _args(rows: object = None) -> tuple:
    """run_sweeps' 33 arguments: labels, uniforms, ..., rows, student_t, trace, feats."""
    labels = np.zeros(3, dtype=np.int64)
    return (labels, np.zeros((5, 3)), *([None] * 27), rows, None, np.zeros((5, 3), np.int8),
            np.zeros((5, 23)))


@pytest.mark.parametrize(("setting", "compiled", "printed"),
                         [("1", False, True), ("0", False, False), ("1", True, False)])
def test_notice_only_while_compiling(monkeypatch, capsys, setting, compiled, printed) -> None:
    fake = _SlowDispatcher(compiled)
    monkeypatch.setattr(kernel, "run_sweeps", fake)
    monkeypatch.setattr(kernel, "NOTICE_AFTER_S", 0.05)
    monkeypatch.setenv("ROMAP_COMPILE_NOTICE", setting)
    args = _args()
    kernel.ensure_compiled(args)
    err = capsys.readouterr().err
    assert (err == kernel.COMPILE_NOTICE + "\n") is printed
    assert fake.calls == ([] if compiled else [0])  # compiled with zero sweeps
    assert not args[0].any()  # the caller's labels untouched


def test_each_kernel_variant_is_compiled_once(monkeypatch) -> None:
    """A model with door rows needs its own specialisation (the rows code is pruned from the
    default's): compiled once per variant, not skipped because another variant exists."""
    fake = _SlowDispatcher(compiled=False)
    monkeypatch.setattr(kernel, "run_sweeps", fake)
    monkeypatch.setenv("ROMAP_COMPILE_NOTICE", "0")
    kernel.ensure_compiled(_args())
    kernel.ensure_compiled(_args())
    kernel.ensure_compiled(_args(rows=True))
    kernel.ensure_compiled(_args(rows=True))
    assert fake.calls == [0, 0]


def test_default_model_leaves_out_rows_and_student_t(segments_dir) -> None:
    from romap.io.paper_format import read_paper_map  # noqa: PLC0415
    from romap.learning.defaults import default_model  # noqa: PLC0415
    from romap.model import build_instances  # noqa: PLC0415

    model = default_model()._fitted_model()
    inst = build_instances(read_paper_map(segments_dir / "a.map"))[0]
    sweeper = kernel.KernelSweeper(model, inst)
    assert sweeper.rows is None
    assert sweeper.student_t is None
