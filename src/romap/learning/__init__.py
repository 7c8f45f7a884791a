"""Weight learning: maximum pseudo-likelihood here; MCMC maximum likelihood in its own module."""

from romap.learning.pseudo_likelihood import (
    DEFAULT_SIGMA,
    PseudoLikelihoodData,
    fit_pseudo_likelihood,
)

__all__ = ["DEFAULT_SIGMA", "PseudoLikelihoodData", "fit_pseudo_likelihood"]
