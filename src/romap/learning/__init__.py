"""Weight learning: maximum pseudo-likelihood, MCMC maximum likelihood, the shipped default model.

:func:`fit_pseudo_likelihood` is exact and convex; :func:`~romap.learning.mcmc_ml.fit_mcmc`
follows the paper (quasi-Newton steps on Gibbs estimates); :func:`default_model` loads the model
shipped in ``romap/data/default_model.json``.
"""

from romap.learning.pseudo_likelihood import (
    DEFAULT_SIGMA,
    PseudoLikelihoodData,
    fit_pseudo_likelihood,
)

__all__ = [
    "DEFAULT_SIGMA",
    "PseudoLikelihoodData",
    "default_model",
    "fit_pseudo_likelihood",
]


def __getattr__(name: str) -> object:
    """``default_model`` loads lazily: it needs the Labeler, which itself imports this package."""
    if name == "default_model":
        from romap.learning.defaults import default_model  # noqa: PLC0415

        return default_model
    msg = f"module {__name__!r} has no attribute {name!r}"
    raise AttributeError(msg)
