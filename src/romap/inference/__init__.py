"""Inference: Gibbs sampling (numpy reference and numba kernel) and exact enumeration."""

from __future__ import annotations

from typing import TYPE_CHECKING

from romap._lazy import lazy_exports

# ``gibbs`` is both a submodule and the function it defines: importing the submodule anywhere
# would set this package's ``gibbs`` attribute to the module, so the function is bound here, at
# import (the kernel compiles lazily; importing it costs the numba import, as any use would).
from romap.inference.gibbs import GibbsResult, gibbs

if TYPE_CHECKING:
    from romap.inference.exact import exact_marginals, exact_mean_features

#: Public names and their modules, imported on first use (see :mod:`romap._lazy`).
_EXPORTS = {
    "exact_marginals": "romap.inference.exact",
    "exact_mean_features": "romap.inference.exact",
}
__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)

__all__ = ["GibbsResult", "exact_marginals", "exact_mean_features", "gibbs"]
