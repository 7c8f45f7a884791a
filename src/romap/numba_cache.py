"""Where numba keeps romap's compiled kernels, so the first run compiles and later runs load.

numba caches next to the source (``__pycache__``) and, when the package folder is read-only (a
system or container install), in the user's cache folder; when neither is writable, a
``cache=True`` function cannot even be defined (numba raises at import). :func:`configure`
runs before romap's kernels are defined and, only in that last case, points numba at a
per-user folder under the temporary directory. ``NUMBA_CACHE_DIR`` set by the user always wins.
"""

from __future__ import annotations

import os
import tempfile
from collections.abc import Callable
from pathlib import Path

import numba

PACKAGE_DIR = Path(__file__).resolve().parent


def _writable(path: Path) -> bool:
    """True when a file can be created in ``path`` (created if missing), as numba checks it."""
    try:
        path.mkdir(parents=True, exist_ok=True)
        with tempfile.TemporaryFile(dir=path):
            return True
    except OSError:
        return False


def user_cache_dir() -> Path:
    """numba's own fallback: ``$XDG_CACHE_HOME`` or ``~/.cache``, then ``numba``."""
    base = os.environ.get("XDG_CACHE_HOME")
    return (Path(base) if base else Path("~/.cache").expanduser()) / "numba"


def choose_cache_dir(writable: Callable[[Path], bool] = _writable) -> Path | None:
    """The folder to force on numba, or None when numba's own choice works."""
    if numba.config.CACHE_DIR:
        return None
    if writable(PACKAGE_DIR / "inference" / "__pycache__") or writable(user_cache_dir()):
        return None
    uid = os.getuid() if hasattr(os, "getuid") else 0
    return Path(tempfile.gettempdir()) / f"romap-numba-cache-{uid}"


_configured = False


def configure() -> None:
    """Make sure romap's ``cache=True`` kernels have somewhere to go (see the module docstring).

    Call before defining kernels; checks once per process."""
    global _configured  # noqa: PLW0603  (one check per process)
    if _configured:
        return
    _configured = True
    forced = choose_cache_dir()
    if forced is not None:
        numba.config.CACHE_DIR = str(forced)
