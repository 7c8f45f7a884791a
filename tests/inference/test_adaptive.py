"""Sampling to convergence: the stopping rule stops early on easy units, continues on hard
ones, reproduces the plain sampler when it holds at once, and is deterministic per seed."""

from __future__ import annotations

import warnings

import numpy as np
import pytest

from romap.errors import RomapError
from romap.inference import gibbs
from romap.inference.adaptive import BatchCounts, StoppingRule, sample_unit
from romap.inference.convergence import SamplerConvergenceWarning, split_rhat
from romap.inference.exact import exact_marginals
from romap.inference.tempering import scaled_model
from romap.inference.trusted import EXACT, SAMPLED, UNCONVERGED, label_map
from romap.labeler import Labeler
from romap.model import build_instances
from romap.segment_map import INFERENCE_METHODS
from tests.model.factories import fitted_model, synthetic_map

PLAIN = {"n_chains": 4, "n_sweeps": 1000, "burn_in": 200, "seed": 3, "backend": "numba"}


def test_a_rule_that_holds_at_once_gives_the_plain_sampler_counts() -> None:
    model = fitted_model("all", seed=1, scale=0.5)
    seg_map = synthetic_map(np.random.default_rng(1), 12)
    (inst,) = build_instances(seg_map)
    loose = StoppingRule(max_rhat=np.inf, max_mcse=np.inf)
    unit = sample_unit(model, inst, 0, loose, **PLAIN)
    plain = gibbs(model, seg_map, **PLAIN)
    assert unit.sweeps == 1000 and unit.converged
    np.testing.assert_array_equal(unit.counts, plain.counts)
    np.testing.assert_array_equal(unit.best_labels, plain.best_labels)


def test_easy_unit_stops_at_the_first_check() -> None:
    model = fitted_model("lengths", seed=0)  # independent segments: chains mix at once
    (inst,) = build_instances(synthetic_map(np.random.default_rng(2), 8))
    unit = sample_unit(model, inst, 0, StoppingRule(max_mcse=0.03, max_sweeps=5000), **PLAIN)
    assert unit.converged and unit.sweeps == 1000
    assert np.all(unit.mcse <= 0.03)


def test_a_tight_error_bound_keeps_sampling_until_it_holds() -> None:
    model = fitted_model("lengths", seed=0)
    (inst,) = build_instances(synthetic_map(np.random.default_rng(2), 8))
    first = sample_unit(model, inst, 0, StoppingRule(max_mcse=0.03), **PLAIN)
    bound = 0.5 * float(first.mcse.max())  # needs about 4x the draws
    unit = sample_unit(model, inst, 0, StoppingRule(max_mcse=bound, max_sweeps=20000), **PLAIN)
    assert unit.converged and 1000 < unit.sweeps < 20000
    assert np.all(unit.mcse <= bound)
    exact, _ = exact_marginals(model, inst)
    assert np.abs(unit.marginals - exact).max() < 5 * bound


def test_hard_unit_runs_to_the_cap_and_is_reported() -> None:
    # weights scaled 2x on a 30-segment hallway: chains stay in different modes (as in the
    # R-hat warning test of test_sampler_moves), so the rule cannot hold
    model = scaled_model(fitted_model("all", seed=4, scale=0.5), 2.0)
    seg_map = synthetic_map(np.random.default_rng(9), 30)
    (inst,) = build_instances(seg_map)
    unit = sample_unit(model, inst, 0, StoppingRule(max_sweeps=2600), **PLAIN)
    assert not unit.converged and unit.sweeps == 2600
    out = label_map(model, seg_map, exact_states=3**9, rule=StoppingRule(max_sweeps=2600),
                    **PLAIN)
    assert [u.method for u in out.units] == [UNCONVERGED]
    labeler = Labeler.from_model(model, exact_states=3**9, max_mcse=0.0125, max_sweeps=2600)
    with pytest.warns(SamplerConvergenceWarning, match="cap of 2600 sweeps"):
        labeler.predict(seg_map)
    # exact small units only (the shipped default): no Monte Carlo limit to name, R-hat only
    plain = Labeler.from_model(model, exact_states=3**9, max_mcse=0.0)
    with pytest.warns(SamplerConvergenceWarning,
                      match=r"disagree after 1000 sweeps per chain \(largest R-hat ([0-9.]+|inf), "
                            r"limit 1\.05\)") as record:
        plain.predict(seg_map)
    assert all("Monte Carlo" not in str(w.message) for w in record)


def test_batch_counts_split_and_error_by_hand() -> None:
    acc = BatchCounts(1, 2, burn_in=2, batch=2, n_temps=1)
    traces = [np.array([[2], [2], [0], [0], [1], [0], [0], [0], [1], [1]]),
              np.array([[1], [1], [0], [1], [0], [1], [0], [1], [0], [1]])]
    w = np.zeros(1)
    for c, trace in enumerate(traces):
        # recorded in uneven chunks: batches must not depend on them
        for at, size in ((0, 3), (3, 4), (7, 3)):
            acc.record(None, c, at, trace=trace[at : at + size], feats=np.zeros((size, 1)),
                       weights=w)
    kept = [t[2:, 0] for t in traces]
    np.testing.assert_array_equal(acc.counts[0], np.bincount(np.concatenate(kept),
                                                             minlength=3))
    rhat, mcse = acc.diagnostics()
    means = np.array([[np.mean(k[i : i + 2] == lab) for lab in range(3)]
                      for k in kept for i in range(0, 8, 2)])
    assert mcse[0] == pytest.approx((means.std(axis=0, ddof=1) / np.sqrt(8)).max())
    halves = np.array([[np.sum(k[lo : lo + 4] == lab) for lab in range(3)]
                       for k in kept for lo in (0, 4)])[:, None, :]
    assert rhat[0] == pytest.approx(split_rhat(halves, 4)[0])


def test_small_units_are_exact_and_seed_free() -> None:
    model = fitted_model("all", seed=5, scale=1.0)
    seg_map = synthetic_map(np.random.default_rng(5), 6, n_hallways=2)
    rule = StoppingRule()
    a = label_map(model, seg_map, exact_states=3**6, rule=rule, **{**PLAIN, "seed": 0})
    b = label_map(model, seg_map, exact_states=3**6, rule=rule, **{**PLAIN, "seed": 11})
    assert [u.method for u in a.units] == [EXACT, EXACT]
    assert a.marginals.tobytes() == b.marginals.tobytes()
    assert a.labels.tobytes() == b.labels.tobytes()
    for inst in build_instances(seg_map):
        exact, _ = exact_marginals(model, inst)
        np.testing.assert_allclose(a.marginals[inst.index], exact, atol=1e-12)
    assert set(a.methods().tolist()) == {INFERENCE_METHODS.index(EXACT)}


def test_same_seed_same_bytes_when_sampled() -> None:
    model = fitted_model("all", seed=6, scale=0.5)
    seg_map = synthetic_map(np.random.default_rng(6), 14)
    labeler = Labeler.from_model(model, exact_states=3**9, max_mcse=0.01, max_sweeps=3000,
                                 block_every=25, seed=4)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", SamplerConvergenceWarning)
        first, second = labeler.predict(seg_map), labeler.predict(seg_map)
    assert first.marginals.tobytes() == second.marginals.tobytes()
    assert first.labels.tobytes() == second.labels.tobytes()
    assert labeler.label(seg_map).units[0].method in (SAMPLED, UNCONVERGED)


def test_bad_rules_are_refused() -> None:
    with pytest.raises(RomapError, match="max_mcse"):
        StoppingRule(max_mcse=0.0).check(1000, 200)
    with pytest.raises(RomapError, match="max_sweeps"):
        StoppingRule(max_sweeps=500).check(1000, 200)


def test_predict_says_how_each_unit_was_labelled() -> None:
    from romap.labelling import label_hallways  # noqa: PLC0415

    model = fitted_model("all", seed=5, scale=1.0)
    seg_map = synthetic_map(np.random.default_rng(5), 6, n_hallways=2)
    seg_map.hallways[seg_map.hallways == 1] = -1  # one unit, the rest unlabelled
    labeler = Labeler.from_model(model, exact_states=3**6, max_mcse=0.0125)
    out = label_hallways(seg_map, labeler)
    held = seg_map.hallways == 0
    assert set(out.inference[held].tolist()) == {INFERENCE_METHODS.index(EXACT)}
    assert set(out.inference[~held].tolist()) == {-1}
    plain = label_hallways(out, Labeler.from_model(model))
    assert plain.inference is None  # a plain labeller does not say; no stale value is kept
