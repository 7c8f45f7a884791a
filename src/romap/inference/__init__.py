"""Inference: Gibbs sampling (numpy reference and numba kernel) and exact enumeration."""

from __future__ import annotations

from typing import TYPE_CHECKING

from romap._lazy import lazy_exports

if TYPE_CHECKING:
    from romap.inference.exact import exact_marginals, exact_mean_features
    from romap.inference.gibbs import GibbsResult, gibbs

#: Public names and their modules, imported on first use (see :mod:`romap._lazy`).
_EXPORTS = {
    "GibbsResult": "romap.inference.gibbs",
    "exact_marginals": "romap.inference.exact",
    "exact_mean_features": "romap.inference.exact",
    "gibbs": "romap.inference.gibbs",
}
__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)

__all__ = ["GibbsResult", "exact_marginals", "exact_mean_features", "gibbs"]
