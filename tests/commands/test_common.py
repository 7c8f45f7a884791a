"""The rules every verb follows: one seed rule, no abbreviated flags, the verb's own usage on a
usage error, png/svg/pdf pictures, no "(default: None)" in help."""

from __future__ import annotations

import pytest

from romap.cli import build_parser, main
from romap.commands._common import seed_value
from romap.limits import MAX_SEED

SEEDED_VERBS = ("demo", "evaluate", "label", "map", "simulate", "train")


def _verbs() -> dict:
    parser = build_parser()
    sub = next(a for a in parser._actions if a.dest == "verb")
    return dict(sub.choices)


@pytest.mark.parametrize("verb", SEEDED_VERBS)
@pytest.mark.parametrize("seed", ["-1", str(MAX_SEED + 1), "x", "1.5"])
def test_every_verb_refuses_the_same_bad_seeds(verb: str, seed: str,
                                               capsys: pytest.CaptureFixture) -> None:
    with pytest.raises(SystemExit) as info:
        main([verb, "--seed", seed])
    assert info.value.code == 2
    err = capsys.readouterr().err
    assert f"romap {verb}: error: argument --seed: expected an integer in 0..{MAX_SEED}" in err
    assert err.startswith(f"usage: romap {verb}")


@pytest.mark.parametrize("verb", SEEDED_VERBS)
def test_every_verb_takes_the_same_seed_range(verb: str) -> None:
    action = next(a for a in _verbs()[verb]._actions if a.dest == "seed")
    assert action.type is seed_value
    assert seed_value("0") == 0
    assert seed_value(str(MAX_SEED)) == MAX_SEED


def test_abbreviated_flags_are_refused(capsys: pytest.CaptureFixture) -> None:
    with pytest.raises(SystemExit) as info:
        main(["evaluate", "somewhere", "--jo", "2"])
    assert info.value.code == 2
    err = capsys.readouterr().err
    assert err.startswith("usage: romap evaluate")
    assert "unrecognized arguments: --jo 2" in err


@pytest.mark.parametrize("verb", sorted(_verbs()))
def test_unknown_flag_shows_the_verbs_usage(verb: str, capsys: pytest.CaptureFixture) -> None:
    with pytest.raises(SystemExit):
        main([verb, "--no-such-flag"])
    assert capsys.readouterr().err.startswith(f"usage: romap {verb}")


@pytest.mark.parametrize("verb", sorted(_verbs()))
def test_every_verb_has_quiet_and_no_default_none(verb: str) -> None:
    parser = _verbs()[verb]
    text = parser.format_help()
    assert "(default: None)" not in text
    assert "(default: False)" not in text
    quiet = next(a for a in parser._actions if a.dest == "quiet")
    assert quiet.option_strings == ["--quiet", "-q"]


@pytest.mark.parametrize("verb", ["convert", "extract", "label", "map", "simulate"])
def test_every_map_making_verb_has_plot(verb: str) -> None:
    help_text = _verbs()[verb].format_help()
    assert "--plot FILE" in help_text
    assert ".png, .svg, .pdf" in " ".join(help_text.split())


@pytest.mark.parametrize(("flags", "message"), [
    (["--chains", "1000000"], "--chains must be in 1..1000, got 1000000"),
    (["--sweeps", "100000000"], "--sweeps must be in 1..1000000, got 100000000"),
    (["--sweeps", "10", "--burn-in", "10"], "--burn-in must be in 0..sweeps-1 = 9, got 10"),
    (["--chains", "1000", "--sweeps", "5000"], "--chains x sweeps must be at most 2000000"),
])
def test_label_bounds_the_sampler(tmp_path, capsys: pytest.CaptureFixture, flags: list[str],
                                  message: str) -> None:
    import numpy as np  # noqa: PLC0415

    from romap.io.paper_format import write_paper_map  # noqa: PLC0415
    from tests.model.factories import synthetic_map  # noqa: PLC0415

    map_path = tmp_path / "t.map"
    write_paper_map(synthetic_map(np.random.default_rng(0), 6), map_path)
    assert main(["label", str(map_path), "--out", str(tmp_path / "o.json"), *flags]) == 1
    assert message in capsys.readouterr().err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["t.map"]


def test_a_failed_picture_leaves_the_old_map(tmp_path, capsys: pytest.CaptureFixture) -> None:
    import numpy as np  # noqa: PLC0415

    from romap.io.paper_format import write_paper_map  # noqa: PLC0415
    from tests.model.factories import synthetic_map  # noqa: PLC0415

    map_path, out = tmp_path / "t.map", tmp_path / "o.json"
    write_paper_map(synthetic_map(np.random.default_rng(1), 6), map_path)
    out.write_text("old")
    (tmp_path / "blocked").write_text("a file where a folder is needed")
    code = main(["label", str(map_path), "--out", str(out), "--plot",
                 str(tmp_path / "blocked" / "p.png"), "--sweeps", "20", "--burn-in", "5"])
    assert code == 1 and capsys.readouterr().err.startswith("romap label: error: ")
    assert out.read_text() == "old"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["blocked", "o.json", "t.map"]
