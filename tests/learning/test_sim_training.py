"""Simulated training data: randomised worlds, the cache, the sim share, nested choice, CLI."""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from romap.cli import main
from romap.errors import RomapError
from romap.io.paper_format import format_paper_map
from romap.learning import sim_data
from romap.learning.model_file import read_training_record
from romap.learning.sim_data import simulated_training_maps, take_share, world_map_path
from romap.learning.sim_mixing import SimMixedLearner, choose_sim_weight
from romap.segment_map import NO_HALLWAY
from romap.sim.randomised import randomised_style, randomised_world
from tests.evaluation.synthetic import synthetic_environments, synthetic_hallway


def test_randomised_styles_span_the_promised_ranges() -> None:
    styles = [randomised_style(s) for s in range(200)]
    assert randomised_style(5) == randomised_style(5)
    lo = min(s.door_width[0] for s in styles)
    hi = max(s.double_door_width[1] for s in styles)
    deep = max(s.double_recess_depth[1] for s in styles)
    assert 0.7 <= lo < 0.75 and 1.95 < hi <= 2.0 and 0.55 < deep <= 0.6
    assert min(s.recess_depth[0] for s in styles) < 0.02
    assert max(s.double_share for s in styles) > 0.5 and max(s.open_share for s in styles) > 0.35
    for s in styles:
        assert s.door_width[0] < s.door_width[1] and abs(sum(s.clutter_mix.values()) - 1) < 1e-9
    world = randomised_world(3, hallway_length=(12.0, 12.0))
    assert world.style == "random" and world.doors


def test_take_share_counts_segments() -> None:
    rng = np.random.default_rng(0)
    sims = [synthetic_hallway(rng) for _ in range(5)]
    sizes = [len(m) for m in sims]
    assert take_share(sims, 0.0, 100) == []
    got = take_share(sims, 1.0, sizes[0] + 1)
    assert len(got) == 2  # the first alone is one segment short
    assert len(take_share(sims, 100.0, 100)) == 5
    with pytest.raises(RomapError, match="weight"):
        take_share(sims, -1.0, 10)


def test_cache_is_written_once_and_read_back(tmp_path: Path,
                                             monkeypatch: pytest.MonkeyPatch) -> None:
    calls = []

    def fake(seed: int, length: float = 30.0):
        calls.append(seed)
        return replace(synthetic_hallway(np.random.default_rng(seed)), source=f"w{seed}")

    monkeypatch.setattr(sim_data, "simulate_training_map", fake)
    first = simulated_training_maps(2, seed=4, cache_dir=tmp_path)
    again = simulated_training_maps(2, seed=4, cache_dir=tmp_path)
    assert calls == [4, 5] and world_map_path(tmp_path, 5).is_file()
    for a, b in zip(first, again, strict=True):
        np.testing.assert_allclose(a.starts, b.starts, atol=1e-9)
        np.testing.assert_array_equal(a.true_labels, b.true_labels)
        assert a.source == b.source
    assert [m.source for m in again] == ["sim:random-4", "sim:random-5"]


def test_one_real_simulated_map_is_labelled_and_in_a_hallway() -> None:
    seg_map = sim_data.simulate_training_map(2, length=20.0)
    assert len(seg_map) > 5
    assert np.all(seg_map.true_labels >= 0) and np.all(seg_map.hallways != NO_HALLWAY)
    assert set(np.unique(seg_map.true_labels)) >= {0, 1}


def test_nested_weight_never_scores_simulated_maps() -> None:
    envs = synthetic_environments(3, seed=1, hallways=1)
    real = [replace(h, source=e.name) for e in envs for h in e.hallways]
    rng = np.random.default_rng(2)
    sims = [replace(synthetic_hallway(rng), source="sim") for _ in range(3)]
    weight, scores = choose_sim_weight(real, sims, (0.0, 0.5), features="lengths", sigma=1.0)
    assert set(scores) == {0.0, 0.5} and weight == max(scores, key=lambda w: (scores[w], -w))
    learner = SimMixedLearner(sims, nested=(0.0, 0.5), features="lengths", sigma=1.0).fit(real)
    assert learner.weight == weight and learner.nested_scores_ == scores
    moved = [replace(m, source=f"/elsewhere/{m.source}") for m in real]
    assert choose_sim_weight(moved, sims, (0.0, 0.5), features="lengths", sigma=1.0) == (
        weight, scores)  # the path a file was given by does not change the choice
    with pytest.raises(RomapError, match="2 environments"):
        choose_sim_weight(real[:1], sims, (0.0, 0.5), features="lengths")


def test_train_with_simulated_maps_records_them(tmp_path: Path,
                                                monkeypatch: pytest.MonkeyPatch,
                                                capsys: pytest.CaptureFixture[str]) -> None:
    folder = tmp_path / "maps"
    folder.mkdir()
    for env in synthetic_environments(2, seed=3, hallways=1):
        (folder / f"{env.name}.map").write_text(format_paper_map(env.hallways[0], scale=1.0))
    monkeypatch.setattr(sim_data, "simulate_training_map", lambda seed, length=30.0: replace(
        synthetic_hallway(np.random.default_rng(seed)), source=f"w{seed}"))
    out = tmp_path / "m.json"
    args = ["train", str(folder), "--features", "lengths", "--scale", "1", "--sim", "2",
            "--sim-cache", str(tmp_path / "cache"), "--sim-weight", "0.5", "--chains", "6",
            "--block-every", "20", "--out", str(out), "--quiet"]
    assert main(args) == 0
    record = read_training_record(out)
    sim = record["simulated"]
    assert sim["worlds"] == 2 and sim["weight"] == 0.5 and sim["weight_chosen_by"] == "given"
    assert sim["hallways_used"] >= 1 and "--sim 2 --sim-seed 0 --sim-weight 0.5" in \
        record["command"]
    params = json.loads(out.read_text())["params"]
    assert params["n_chains"] == 6 and params["block_every"] == 20
    assert "simulated hallways" in capsys.readouterr().out


@pytest.mark.parametrize(("flags", "message"), [
    (["--sim-weight", "0.5"], "need simulated worlds"),
    (["--sim", "1", "--nested-sim-weight", "a,b"], "comma-separated"),
    (["--sim", "-1"], "--sim must be >= 0"),
    (["--chains", "0"], "--chains must be >= 1"),
])
def test_train_bad_sim_flags(tmp_path: Path, flags: list[str], message: str,
                             capsys: pytest.CaptureFixture[str]) -> None:
    folder = tmp_path / "maps"
    folder.mkdir()
    env = synthetic_environments(1, seed=3, hallways=1)[0]
    (folder / "e0.map").write_text(format_paper_map(env.hallways[0], scale=1.0))
    status = main(["train", str(folder), "--scale", "1", *flags, "--out",
                   str(tmp_path / "m.json"), "--quiet"])
    assert status == 1
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err
