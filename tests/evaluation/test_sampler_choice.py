"""``romap evaluate --sampler``: the factories hand the chosen sampler settings to every fold."""

from __future__ import annotations

import pickle

from romap.evaluation.methods import SAMPLER_PARAMS, romap_factory, shipped_sampler
from romap.learning.defaults import default_model


def test_shipped_sampler_is_the_packaged_models() -> None:
    params = default_model().get_params()
    assert shipped_sampler() == {k: params[k] for k in SAMPLER_PARAMS}


def test_factories_pass_the_sampler_to_each_fold() -> None:
    sampler = {"exact_states": 81, "max_mcse": 0.02, "block_every": 50,
               "block_moves": "cluster"}
    for made in (romap_factory("all", "pl", None, sampler),
                 romap_factory("all", "pl", [0.5, 1.0], sampler)):
        factory = pickle.loads(pickle.dumps(made))  # folds may run in worker processes
        est = factory(3)
        inner = getattr(est, "candidates", None)
        labelers = [f(3) for _, f in inner] if inner else [est]
        for labeler in labelers:
            assert {k: getattr(labeler, k) for k in sampler} == sampler
    plain = romap_factory("all")(0)
    assert (plain.exact_states, plain.max_mcse, plain.block_every) == (0, 0.0, 0)
