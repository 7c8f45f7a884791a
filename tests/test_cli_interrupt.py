"""Ctrl-C while a verb starts (its imports, numba loading or compiling) or runs: one line, 130."""

from __future__ import annotations

import argparse

import pytest

from romap import cli


def test_interrupt_while_importing_the_verb(monkeypatch, capsys) -> None:
    def interrupted(sub: argparse._SubParsersAction, name: str) -> None:
        raise KeyboardInterrupt

    monkeypatch.setattr(cli, "register_verb", interrupted)
    assert cli.main(["label", "x.map", "--out", "x.json"]) == 130
    assert capsys.readouterr().err == "romap: interrupted\n"


def test_interrupt_while_the_verb_runs(monkeypatch, capsys, tmp_path) -> None:
    """The kernel's first compile happens inside the verb's run (``ensure_compiled``)."""
    from romap.commands import stats  # noqa: PLC0415

    def compiling(args: argparse.Namespace) -> int:
        raise KeyboardInterrupt

    monkeypatch.setattr(stats, "run", compiling)
    seg_map = tmp_path / "m.map"
    seg_map.write_text("")
    assert cli.main(["stats", str(seg_map)]) == 130
    assert capsys.readouterr().err == "romap stats: interrupted\n"


@pytest.mark.parametrize("argv", [["--help"], ["label", "--help"]])
def test_help_still_exits_normally(argv: list[str]) -> None:
    with pytest.raises(SystemExit) as done:
        cli.main(argv)
    assert done.value.code == 0
