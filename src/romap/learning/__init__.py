"""Weight learning: maximum pseudo-likelihood, MCMC maximum likelihood, the shipped default model.

:func:`fit_pseudo_likelihood` is exact and convex; :func:`~romap.learning.mcmc_ml.fit_mcmc`
follows the paper (quasi-Newton steps on Gibbs estimates); :func:`default_model` loads the model
shipped in ``romap/data/default_model.json``.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from romap._lazy import lazy_exports

if TYPE_CHECKING:
    from romap.learning.defaults import default_model
    from romap.learning.pseudo_likelihood import (
        DEFAULT_SIGMA,
        PseudoLikelihoodData,
        fit_pseudo_likelihood,
    )

#: Public names and their modules, imported on first use (see :mod:`romap._lazy`); this also
#: lets ``default_model`` (which needs the Labeler, itself importing this package) load late.
_EXPORTS = {
    "DEFAULT_SIGMA": "romap.learning.pseudo_likelihood",
    "PseudoLikelihoodData": "romap.learning.pseudo_likelihood",
    "default_model": "romap.learning.defaults",
    "fit_pseudo_likelihood": "romap.learning.pseudo_likelihood",
}
__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)

__all__ = [
    "DEFAULT_SIGMA",
    "PseudoLikelihoodData",
    "default_model",
    "fit_pseudo_likelihood",
]
