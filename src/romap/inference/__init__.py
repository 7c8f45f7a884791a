"""Inference: Gibbs sampling (numpy reference and numba kernel) and exact enumeration."""

from romap.inference.exact import exact_marginals, exact_mean_features
from romap.inference.gibbs import GibbsResult, gibbs

__all__ = ["GibbsResult", "exact_marginals", "exact_mean_features", "gibbs"]
