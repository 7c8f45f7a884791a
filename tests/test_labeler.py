"""Labeler estimator contract, persistence, and the ``romap label`` verb."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from romap.cli import main
from romap.errors import InputError, RomapError
from romap.io.formats import write_map
from romap.io.paper_format import read_paper_map, write_paper_map
from romap.labeler import FORMAT_VERSION, Labeler
from romap.segment_map import NO_HALLWAY
from tests.model.factories import synthetic_map

FAST = {"n_chains": 2, "n_sweeps": 120, "burn_in": 20}


@pytest.fixture(scope="module")
def train_maps() -> list:
    rng = np.random.default_rng(0)
    return [synthetic_map(rng, 40) for _ in range(3)]


@pytest.fixture(scope="module")
def fitted(train_maps: list) -> Labeler:
    return Labeler("all", **FAST).fit(train_maps)


def test_fit_sets_attributes_and_predicts(fitted: Labeler) -> None:
    assert fitted.weights_.shape == (21,)
    assert fitted.feature_names_[0] == "bias:W"
    assert set(fitted.submodels_) >= {"length", "wall_alignment", "wall_relation"}
    test = synthetic_map(np.random.default_rng(9), 40)
    out = fitted.predict(test)
    assert out is not test and np.all(test.labels == -1)
    assert out.marginals.shape == (40, 3)
    np.testing.assert_array_equal(out.labels, np.argmax(out.marginals, axis=1))
    assert (out.labels == test.true_labels).mean() > 0.8
    np.testing.assert_allclose(fitted.predict_proba(test), out.marginals)


@pytest.mark.parametrize("features", ["lengths", "lengths+neighbors"])
def test_feature_sets_fit(train_maps: list, features: str) -> None:
    lab = Labeler(features, **FAST).fit(train_maps[0])
    assert lab.predict_proba(train_maps[1]).shape == (40, 3)


def test_unfitted_predict_is_a_clear_error() -> None:
    with pytest.raises(RomapError, match="not fitted"):
        Labeler().predict(synthetic_map(np.random.default_rng(0), 3))


def test_fit_needs_true_labels() -> None:
    seg_map = synthetic_map(np.random.default_rng(0), 5)
    seg_map.true_labels[0] = -1
    with pytest.raises(RomapError, match="without a true label"):
        Labeler("lengths").fit([seg_map])


def test_save_load_round_trip(fitted: Labeler, tmp_path: Path) -> None:
    path = tmp_path / "model.json"
    fitted.save(path)
    again = Labeler.load(path)
    assert again.get_params() == fitted.get_params()
    np.testing.assert_array_equal(again.weights_, fitted.weights_)
    test = synthetic_map(np.random.default_rng(3), 20)
    np.testing.assert_array_equal(again.predict(test).marginals, fitted.predict(test).marginals)


def _template(doc: dict, name: str) -> dict:
    """The ``params`` of the named template in a saved model document."""
    return next(t["params"] for t in doc["model"]["templates"] if t["name"] == name)


@pytest.mark.parametrize(("edit", "message"), [
    (lambda d: d.update(format_version=FORMAT_VERSION + 1),
     "format_version: unsupported version 2, this romap reads version 1"),
    (lambda d: d.update(format_version=True),
     "format_version: unsupported version True, this romap reads version 1"),
    (lambda d: d.update(format="romap-map"),
     'not a romap model file (expected "format": "romap-model")'),
    (lambda d: d.update(extra=1),
     "the model file: unknown key 'extra', expected some of format, format_version, model, "
     "params, romap_version, training"),
    (lambda d: d["model"]["templates"][0].update(name="colour"),
     "malformed model file: unknown template 'colour', known: bias, door_indentation, "
     "door_indentation_t, door_rows, indentation_variance, length, length_d, length_t, "
     "neighbors, no_wall, recess, wall_alignment, wall_relation, wall_relation_u"),
    (lambda d: _template(d, "wall_alignment").update(std=0.0),
     "model.templates[3].params.std: expected a scale in [1e-09, 1e+09], got 0.0"),
    (lambda d: _template(d, "indentation_variance").update(std=-1.0),
     "model.templates[7].params.std: expected a scale in [1e-09, 1e+09], got -1.0"),
    (lambda d: d["model"].update(weights=[1.0]),
     "malformed model file: expected 21 weights, got shape (1,)"),
    (lambda d: d["model"]["weights"].__setitem__(0, 1e300),
     "model.weights[0]: expected a finite number of at most 1e+06 in magnitude, got 1e+300"),
    (lambda d: d["model"]["templates"][1]["params"].pop("log_length"),
     "model.templates[1].params: missing key 'log_length'"),
    (lambda d: d["model"]["templates"][1]["params"].update(colour=1),
     "model.templates[1].params: unknown key 'colour', expected some of log_length"),
    (lambda d: d["params"].update(n_sweeps="many"),
     "params.n_sweeps: expected an integer, got 'many'"),
    (lambda d: d["params"].update(n_chains=1000000),
     "params.n_chains must be in 1..1000, got 1000000"),
    (lambda d: d["params"].update(n_sweeps=100000000),
     "params.n_sweeps must be in 1..1000000, got 100000000"),
    (lambda d: d["params"].update(n_chains=1000, n_sweeps=10000),
     "params.n_chains x params.n_sweeps must be at most 2000000 (memory grows with it), "
     "got 1000 x 10000"),
    (lambda d: d["params"].update(seed=-1),
     "params.seed: expected an integer in 0..4294967295, got -1"),
    (lambda d: d["params"].update(sigma=float("inf")),
     "params.sigma: expected a number in (0, 1e+06], got inf"),
    (lambda d: d["params"].update(sigma=-1.0),
     "params.sigma: expected a number in (0, 1e+06], got -1.0"),
    (lambda d: d["params"].update(backend="gpu"),
     "params.backend: expected one of auto, numba, numpy, got 'gpu'"),
    (lambda d: d["params"].update(colour="red"),
     "params: unknown key 'colour', expected some of anneal, backend, block_every, "
     "block_moves, burn_in, decision, exact_states, features, max_mcse, max_sweeps, min_beta, "
     "n_chains, n_sweeps, n_temps, seed, sigma, start, swap_every"),
    (lambda d: d["params"].update(max_mcse=0.7),
     "params.max_mcse: expected a number in [0, 0.5], got 0.7"),
    (lambda d: d["params"].update(exact_states=-1),
     "params.exact_states: expected an integer in 0..531441, got -1"),
    (lambda d: d["params"].update(block_moves="most"),
     "params.block_moves: expected one of all, cluster, got 'most'"),
    (lambda d: _template(d, "length")["log_length"][0].update(std=0.0),
     "model.templates[1].params.log_length[0].std: expected a scale in [1e-09, 1e+09], got 0.0"),
    (lambda d: _template(d, "wall_alignment").update(std=0.0),
     "model.templates[3].params.std: expected a scale in [1e-09, 1e+09], got 0.0"),
    (lambda d: _template(d, "wall_alignment").update(std=-0.5),
     "model.templates[3].params.std: expected a scale in [1e-09, 1e+09], got -0.5"),
    (lambda d: _template(d, "door_indentation")["indentation"].update(std=-1.0),
     "model.templates[4].params.indentation.std: expected a scale in [1e-09, 1e+09], got -1.0"),
    (lambda d: _template(d, "length")["log_length"][1].update(mean="nan"),
     "model.templates[1].params.log_length[1].mean: expected a finite number of at most 1e+12 "
     "in magnitude, got 'nan'"),
    (lambda d: _template(d, "length")["log_length"][1].update(mean=True),
     "model.templates[1].params.log_length[1].mean: expected a finite number of at most 1e+12 "
     "in magnitude, got True"),
    (lambda d: _template(d, "wall_relation")["distance"][0].update(width=0),
     "model.templates[5].params.distance[0].width: expected a scale in [1e-09, 1e+09], got 0"),
    (lambda d: _template(d, "wall_relation")["angle"][1].update(logp=[]),
     "model.templates[5].params.angle[1].logp: expected a list of 9 entries, got 0"),
    (lambda d: _template(d, "wall_relation")["angle"][1].update(logp=[-1.0, -2.0]),
     "model.templates[5].params.angle[1].logp: expected a list of 9 entries, got 2"),
    (lambda d: _template(d, "wall_relation")["distance"][1].update(lo=-1.5),
     "malformed model file: the distance histograms of all labels must share 'lo' and 'width'"),
    (lambda d: _template(d, "wall_relation")["distance"][0]["logp"].__setitem__(3, "inf"),
     "model.templates[5].params.distance[0].logp[3]: expected a finite number of at most "
     "1e+12 in magnitude, got 'inf'"),
    (lambda d: _template(d, "length")["log_length"].pop(),
     "model.templates[1].params.log_length: expected a list of 3 entries, got 2"),
    (lambda d: d.update(params=[4, 1000]), "params: expected an object, got a list"),
    (lambda d: d["model"]["weights"].__setitem__(3, -50.0),
     "weight of log-likelihood feature 'length:W' is -50, must be >= 0"),
])
def test_load_refuses_bad_files(fitted: Labeler, tmp_path: Path, edit, message: str) -> None:
    doc = fitted.to_dict()
    edit(doc)
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(doc))
    with pytest.raises(InputError) as info:
        Labeler.load(path)
    assert str(info.value) == f"{path}: {message}"
    assert "\n" not in str(info.value)


def test_load_reports_json_syntax_line(tmp_path: Path) -> None:
    path = tmp_path / "broken.json"
    path.write_text('{\n "format": "romap-model",\n oops\n}')
    with pytest.raises(InputError, match=r"broken.json:3: not valid JSON"):
        Labeler.load(path)


@pytest.mark.parametrize(("text", "message"), [
    ('{"format": "romap-model", "format_version": ' + "9" * 5000 + "}",
     "not valid JSON: an integer of 5000 digits (at most 100)"),
    ('{"format": "romap-model", "params": ' + "[" * 6000 + "]" * 6000 + "}",
     "not valid JSON: nested too deeply"),
])
def test_load_refuses_hostile_json(tmp_path: Path, text: str, message: str) -> None:
    path = tmp_path / "hostile.json"
    path.write_text(text)
    with pytest.raises(InputError) as info:
        Labeler.load(path)
    assert str(info.value) == f"{path}: {message}"


def test_cli_label_writes_json(fitted: Labeler, tmp_path: Path,
                               capsys: pytest.CaptureFixture) -> None:
    model_path, map_path = tmp_path / "m.json", tmp_path / "test.map"
    fitted.save(model_path)
    test = synthetic_map(np.random.default_rng(4), 30)
    write_paper_map(test, map_path)
    out = tmp_path / "out" / "labelled.json"
    code = main(["label", str(map_path), "--model", str(model_path), "--out", str(out),
                 "--seed", "3", "--sweeps", "60", "--burn-in", "10"])
    assert code == 0
    assert "accuracy" in capsys.readouterr().out
    doc = json.loads(out.read_text())
    assert len(doc["segments"]) == 30
    seg = doc["segments"][0]
    assert seg["label"] in "WDO" and len(seg["marginals"]) == 3
    assert seg["id"] == read_paper_map(map_path).ids[0]
    assert pytest.approx(sum(seg["marginals"])) == 1.0


def test_cli_label_bad_model_is_one_line_error(tmp_path: Path,
                                               capsys: pytest.CaptureFixture) -> None:
    map_path = tmp_path / "t.map"
    write_paper_map(synthetic_map(np.random.default_rng(5), 4), map_path)
    code = main(["label", str(map_path), "--model", str(tmp_path / "missing.json"), "--out",
                 str(tmp_path / "o.json")])
    err = capsys.readouterr().err.strip()
    assert code == 1
    assert err == f"romap label: error: {tmp_path / 'missing.json'}: no such file"


@pytest.mark.parametrize(("flags", "named"), [
    (["--exact-states", "-5"], "--exact-states in [0, 531441]"),
    (["--exact-states", "99999999999999999999"], "--exact-states in [0, 531441]"),
    (["--max-mcse", "nan"], "--max-mcse in [0, 0.5]"),
    (["--max-mcse", "0.01", "--max-sweeps", "10"], "--max-sweeps (10) must be at least"),
])
def test_cli_label_trust_flags_out_of_range(tmp_path: Path, capsys: pytest.CaptureFixture,
                                            flags: list[str], named: str) -> None:
    """Enumeration and convergence budgets are range-checked in one line, before any work
    (a budget of 10^20 labellings used to reach numpy's allocator)."""
    map_path, out = tmp_path / "t.map", tmp_path / "o.json"
    write_paper_map(synthetic_map(np.random.default_rng(5), 4), map_path)
    code = main(["label", str(map_path), "--out", str(out), *flags])
    err = capsys.readouterr().err
    assert code == 1 and named in err and err.count("\n") == 1
    assert not out.exists()


def test_cli_label_shared_maps(segments_dir: Path, tmp_path: Path) -> None:
    """Leave-one-environment-out on the paper's data: fit on three, label the fourth."""
    maps = {e: read_paper_map(segments_dir / f"{e}.map") for e in "alnu"}
    labeler = Labeler("all", n_chains=2, n_sweeps=300, burn_in=60)
    labeler.fit([maps["a"], maps["l"], maps["n"]]).save(tmp_path / "m.json")
    out = tmp_path / "u.json"
    assert main(["label", str(segments_dir / "u.map"), "--model", str(tmp_path / "m.json"),
                 "--out", str(out)]) == 0
    doc = json.loads(out.read_text())
    truth = [s["true_label"] for s in doc["segments"]]
    pred = [s["label"] for s in doc["segments"]]
    assert np.mean(np.array(truth) == np.array(pred)) > 0.85


def test_cli_label_without_model_uses_the_shipped_one(segments_dir: Path, tmp_path: Path,
                                                      capsys: pytest.CaptureFixture) -> None:
    """The shipped model was trained on all four maps, so this checks wiring, not generalisation."""
    out, picture = tmp_path / "a.json", tmp_path / "a.png"
    assert main(["label", str(segments_dir / "a.map"), "--out", str(out), "--plot",
                 str(picture)]) == 0
    assert capsys.readouterr().out == (
        f"labelled 63 segments of {segments_dir / 'a.map'}: accuracy 100.0% against the true "
        "labels (this map was in the model's training data)\n")
    doc = json.loads(out.read_text())
    assert all(s["label"] in {"W", "D", "O"} for s in doc["segments"])
    assert picture.stat().st_size > 0


def test_cli_label_checks_outputs_before_work(segments_dir: Path, tmp_path: Path,
                                              capsys: pytest.CaptureFixture) -> None:
    code = main(["label", str(segments_dir / "a.map"), "--out", str(tmp_path / "a.csv")])
    assert code == 1
    assert capsys.readouterr().err.strip() == (
        f"romap label: error: {tmp_path / 'a.csv'}: --out must be a .json file "
        "(a romap map document)")
    code = main(["label", str(segments_dir / "a.map"), "--out", str(tmp_path / "a.json"),
                 "--plot", str(tmp_path / "a.jpg")])
    assert code == 1
    assert not (tmp_path / "a.json").exists()


def test_cli_label_notes_only_maps_the_model_was_trained_on(fitted: Labeler, tmp_path: Path,
                                                            capsys: pytest.CaptureFixture
                                                            ) -> None:
    from romap.learning.model_file import save_trained  # noqa: PLC0415
    from romap.learning.training import make_labeler  # noqa: PLC0415

    rng = np.random.default_rng(6)
    train, other = tmp_path / "train.map", tmp_path / "other.map"
    write_paper_map(synthetic_map(rng, 20), train)
    write_paper_map(synthetic_map(rng, 20), other)
    learner = make_labeler("lengths", **FAST).fit([read_paper_map(train)])
    model = tmp_path / "m.json"
    save_trained(learner, model, files=[train], command="romap train train.map")
    for path, note in ((train, " (this map was in the model's training data)"), (other, "")):
        assert main(["label", str(path), "--model", str(model), "--out",
                     str(tmp_path / "o.json")]) == 0
        out = capsys.readouterr().out
        assert out.startswith(f"labelled 20 segments of {path}: accuracy ")
        assert out.endswith(f"% against the true labels{note}\n")


def test_cli_label_out_folder_is_refused(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    map_path = tmp_path / "t.map"
    write_paper_map(synthetic_map(np.random.default_rng(5), 4), map_path)
    out = f"{tmp_path / 'onemap.json'}/"
    assert main(["label", str(map_path), "--out", out]) == 1
    assert capsys.readouterr().err == (
        f"romap label: error: {out}: --out must be a .json file, not a folder\n")
    assert not (tmp_path / "onemap.json").exists()


def test_cli_label_unwritable_out_fails_before_sampling(fitted: Labeler, tmp_path: Path,
                                                        capsys: pytest.CaptureFixture,
                                                        monkeypatch: pytest.MonkeyPatch
                                                        ) -> None:
    def refuse(*args, **kwargs):
        raise AssertionError("the sampler ran")

    monkeypatch.setattr(Labeler, "predict", refuse)
    map_path, model = tmp_path / "t.map", tmp_path / "m.json"
    write_paper_map(synthetic_map(np.random.default_rng(5), 4), map_path)
    fitted.save(model)
    for args in (["--out", "/proc/o.json"],
                 ["--out", str(tmp_path / "o.json"), "--plot", "/proc/o.png"]):
        assert main(["label", str(map_path), "--model", str(model), *args]) == 1
        assert capsys.readouterr().err == (
            f"romap label: error: {args[-1]}: cannot write in /proc: No such file or directory\n")


def test_cli_label_leaves_segments_in_no_hallway_unlabelled(segments_dir: Path, tmp_path: Path,
                                                            capsys: pytest.CaptureFixture) -> None:
    """Like ``romap map``: the model describes hallways, so segments in none are not labelled."""
    seg_map = read_paper_map(segments_dir / "a.map")
    seg_map.hallways[:5] = NO_HALLWAY
    source = tmp_path / "partly.json"
    write_map(seg_map, source)
    out = tmp_path / "out.json"
    assert main(["label", str(source), "--out", str(out)]) == 0
    captured = capsys.readouterr()
    assert f"5 segments of {source} belong to no hallway and stay unlabelled" in captured.err
    assert f"labelled 58 segments of {source}" in captured.out
    doc = json.loads(out.read_text())
    assert [s["label"] for s in doc["segments"][:5]] == [None] * 5
    assert all(s["label"] in {"W", "D", "O"} for s in doc["segments"][5:])


def test_warnings_name_a_room_by_its_region_not_by_its_view_hallway() -> None:
    """A room's labelling unit is hallway 0 of its view: warnings must say ``room R7``."""
    from romap.labeler import _where  # noqa: PLC0415
    from romap.segment_map import Region  # noqa: PLC0415

    seg = synthetic_map(np.random.default_rng(0), 6)
    assert _where(seg) == "hallway L0"
    room = Region(id=7, kind="room", outline=np.zeros((0, 2)), wall_lines=(), hallway=-1)
    seg.regions = np.full(len(seg), 7)
    seg.region_table = {7: room}
    assert _where(seg) == "room R7"
