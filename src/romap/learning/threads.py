"""Run small dense linear algebra single-threaded.

L-BFGS-B (scipy >= 1.15) calls BLAS on vectors of a few dozen weights; a multi-threaded OpenBLAS
then spends most of its time waking and spinning threads (measured: a 5.7 s MCMC fit took 1.3 s
with one thread on the 2-core CI machine). ``threadpoolctl`` ships with scikit-learn; without
it this is a no-op.
"""

from __future__ import annotations

import contextlib
from collections.abc import Iterator


@contextlib.contextmanager
def single_blas_thread() -> Iterator[None]:
    """Limit BLAS to one thread inside the block (no-op when threadpoolctl is missing)."""
    try:
        from threadpoolctl import threadpool_limits  # noqa: PLC0415 - optional
    except ImportError:
        yield
        return
    with threadpool_limits(limits=1, user_api="blas"):
        yield
