"""Lazy package exports: a package names what it offers, and each name is imported on first use.

Importing a package should not import everything below it: ``romap --help`` would otherwise pay
for numpy, numba, scipy.optimize and matplotlib. A package's ``__init__`` lists its public names
with the module each comes from and gets ``__getattr__``/``__dir__`` from :func:`lazy_exports`
(PEP 562); ``from romap.io import read_map`` works as before and imports only what it needs.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable


def lazy_exports(package: str, exports: dict[str, str]
                 ) -> tuple[Callable[[str], object], Callable[[], list[str]]]:
    """``(__getattr__, __dir__)`` for ``package`` whose attribute ``name`` is
    ``exports[name]``'s attribute of the same name, imported when first asked for."""
    namespace = importlib.import_module(package).__dict__

    def get_attribute(name: str) -> object:
        module = exports.get(name)
        if module is None:
            msg = f"module {package!r} has no attribute {name!r}"
            raise AttributeError(msg)
        value = getattr(importlib.import_module(module), name)
        namespace[name] = value  # later look-ups skip this function
        return value

    def list_names() -> list[str]:
        return sorted(set(namespace) | set(exports))

    return get_attribute, list_names
