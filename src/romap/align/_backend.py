"""The optional libraries scan alignment runs on (``pip install 'romap[slam]'``), imported on
demand so that the base install works and a missing extra is one line naming the fix."""

from __future__ import annotations

import importlib
import sys
from types import ModuleType

from romap.errors import RomapError

INSTALL_HINT = "pip install 'romap[slam]'"
_PACKAGES = {"small_gicp": "small-gicp", "gtsam": "gtsam"}


def require(module: str) -> ModuleType:
    """Import ``module`` (``small_gicp`` or ``gtsam``); RomapError naming the install command."""
    loaded = sys.modules.get(module)
    if loaded is not None:  # the hot path: registration asks once per call
        return loaded
    try:
        return importlib.import_module(module)
    except ImportError:
        package = _PACKAGES.get(module, module)
        msg = f"scan alignment needs the optional package {package!r}: {INSTALL_HINT}"
        raise RomapError(msg) from None


def require_slam() -> None:
    """Fail at once (before reading a long log) when either library of ``romap[slam]`` is
    missing."""
    for module in _PACKAGES:
        require(module)
