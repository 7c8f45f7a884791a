"""Shared check: the numba kernel and the numpy reference, run from the same labels and uniforms."""

from __future__ import annotations

import numpy as np

from romap.inference.kernel import KernelSweeper
from romap.inference.reference import reference_sweeps
from romap.model import build_instances
from romap.model.instance import HallwayInstance
from romap.model.model import RomapModel
from tests.model.factories import synthetic_map


def assert_kernel_matches_reference(model: RomapModel, rng: np.random.Generator, n_segments: int,
                                    n_sweeps: int) -> np.ndarray:
    """Sweep a random labelling of a synthetic hallway with both samplers; assert identical label
    traces and final labels and features equal to 1e-9 relative. Returns the reference's label
    trace."""
    inst = build_instances(synthetic_map(rng, n_segments))[0]
    return assert_kernel_matches_reference_on(model, inst, rng, n_sweeps)


def assert_kernel_matches_reference_on(model: RomapModel, inst: HallwayInstance,
                                       rng: np.random.Generator, n_sweeps: int) -> np.ndarray:
    """:func:`assert_kernel_matches_reference` on a given instance."""
    labels = rng.integers(0, 3, inst.n)
    uniforms = rng.random((n_sweeps, inst.n))
    ref_labels, ker_labels = labels.copy(), labels.copy()
    trace_ref, feats_ref = reference_sweeps(model, inst, ref_labels, uniforms)
    trace_ker, feats_ker = KernelSweeper(model, inst)(ker_labels, uniforms)
    np.testing.assert_array_equal(trace_ref, trace_ker)
    np.testing.assert_array_equal(ref_labels, ker_labels)
    # relative: the sums hold terms up to ~1e6 (random labels put Walls metres off their line)
    np.testing.assert_allclose(feats_ker, feats_ref, rtol=1e-9, atol=1e-9)
    return trace_ref
