"""The command line starts light: verbs are listed without importing them, and a verb imports
only what it uses (a property of the imports, checked in fresh interpreters, not a timing)."""

from __future__ import annotations

import argparse
import importlib
import json
import subprocess
import sys
from pathlib import Path

import pytest

from romap import cli

SRC = Path(__file__).resolve().parents[1] / "src"
#: Modules that cost most of a second each to import and that most verbs never need.
HEAVY = ("matplotlib", "scipy.optimize", "numba", "scipy.spatial", "numpy", "tqdm", "sklearn")
#: Packages whose public names are loaded lazily (``romap._lazy``).
LAZY_PACKAGES = ("romap", "romap.io", "romap.evaluation", "romap.scans", "romap.inference",
                 "romap.hallways", "romap.learning", "romap.plot")


def imported_after(code: str) -> set[str]:
    """The heavy modules in ``sys.modules`` after running ``code`` in a fresh interpreter."""
    probe = (f"import sys, json\n{code}\n"
             f"print(json.dumps([m for m in {list(HEAVY)!r} if m in sys.modules]))")
    done = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True,
                          env={"PYTHONPATH": str(SRC)}, check=True)
    return set(json.loads(done.stdout.strip().splitlines()[-1]))


def test_importing_the_cli_imports_nothing_heavy() -> None:
    assert imported_after("import romap.cli") == set()


def test_help_imports_no_verb_and_nothing_heavy() -> None:
    code = ("import romap.cli\ntry:\n    romap.cli.main(['--help'])\nexcept SystemExit:\n    pass\n"
            "assert not [m for m in sys.modules if m.startswith('romap.commands.')], "
            "sorted(sys.modules)")
    assert imported_after(code) == set()


def test_label_imports_no_plotting_and_no_optimizer(segments_dir: Path, tmp_path: Path) -> None:
    out = tmp_path / "a.json"
    code = (f"import romap.cli\nassert romap.cli.main(['label', {str(segments_dir / 'a.map')!r}, "
            f"'--out', {str(out)!r}]) == 0")
    heavy = imported_after(code)
    assert out.is_file()
    assert "matplotlib" not in heavy
    assert "scipy.optimize" not in heavy


def test_verb_table_matches_every_verb_module() -> None:
    """Each verb module is in :data:`cli.VERBS` with the help line its ``register`` gives (a
    module missing from the table would be imported by every ``romap`` process)."""
    modules = cli.verb_modules()
    assert set(modules) <= set(cli.VERBS), f"add to cli.VERBS: {set(modules) - set(cli.VERBS)}"
    parser = cli.build_parser()
    sub = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    helps = {choice.dest: choice.help for choice in sub._choices_actions}
    assert helps == {name: cli.VERBS[name] for name in modules}


@pytest.mark.parametrize("verb", cli.verb_modules())
def test_each_verb_alone_builds_its_full_parser(verb: str) -> None:
    parser = cli.build_parser(verb)
    sub = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    assert sub.choices[verb].get_default("func") is not None
    others = [name for name in cli.verb_modules() if name != verb]
    assert all(sub.choices[name].get_default("func") is None for name in others)


def test_chosen_verb_skips_top_level_options() -> None:
    assert cli.chosen_verb(["--version"]) is None
    assert cli.chosen_verb(["-h", "label", "x.map"]) == "label"
    assert cli.chosen_verb([]) is None


def test_unknown_verb_is_a_usage_error(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as stop:
        cli.main(["nosuch"])
    assert stop.value.code == 2
    assert "invalid choice: 'nosuch'" in capsys.readouterr().err


@pytest.mark.parametrize("package", LAZY_PACKAGES)
def test_lazy_exports_resolve_to_their_modules(package: str) -> None:
    module = importlib.import_module(package)
    for name in module.__all__:
        value = getattr(module, name)
        assert value is not None
        assert name in dir(module)
    with pytest.raises(AttributeError, match="no attribute 'no_such_name'"):
        getattr(module, "no_such_name")  # noqa: B009
