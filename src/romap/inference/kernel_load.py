"""Load a cached numba kernel without initialising numba's whole compiler (a faster warm start).

Before numba looks up a cached function on disk, its dispatcher "refreshes" the target context:
it imports and registers every implementation numba has (``numba.np.arraymath``, whose import
probes BLAS by importing ``scipy.linalg``, the typed containers, random, polynomials...). That
refresh is what compiling needs; loading the machine code of an already compiled function needs
only numba's runtime (NRT) and the cache file. On this project's machine it was about 0.6 s of
CPU of a warm ``romap label a.map`` (issue 17 item 3).

:func:`load_cached` does the lookup numba's ``Dispatcher.compile`` does on a cache hit, minus the
refresh: same index key, same validity check of the index against the source file, same
registration of the loaded overload. It uses numba internals, so anything unexpected (another
numba version, the cache disabled, a miss) returns False and the caller compiles or loads the
ordinary way; a later compile in the same process refreshes the context as usual.
"""

from __future__ import annotations

from typing import Any


def load_cached(dispatcher: Any, args: tuple) -> bool:
    """Give ``dispatcher`` its overload for the types of ``args`` from numba's disk cache;
    True when it has one afterwards (loaded now or before), False to compile the usual way."""
    try:
        from numba.core.compiler_lock import global_compiler_lock  # noqa: PLC0415
        from numba.core.runtime.nrt import rtsys  # noqa: PLC0415

        sig = tuple(dispatcher.typeof_pyval(a) for a in args)
        if sig in dispatcher.overloads:
            return True
        ctx = dispatcher.targetctx
        with global_compiler_lock:
            rtsys.initialize(ctx)  # what the refresh does first: the runtime the kernel needs
            cres = dispatcher._cache._load_overload(sig, ctx)
            if cres is None or cres.objectmode:
                return False
            ctx.insert_user_function(cres.entry_point, cres.fndesc, [cres.library])
            dispatcher.add_overload(cres)
    except Exception:  # any numba internals mismatch: the ordinary path
        return False
    return True


__all__ = ["load_cached"]
