"""Many logs at once: ``romap batch``. Each log is mapped as ``romap map`` maps it, into its own
folder, on a local process pool or a Dask cluster; one bad log never stops the others.

:func:`run_batch` is the entry point; :mod:`~romap.batch.job` maps one log,
:mod:`~romap.batch.schedulers` spreads the logs, :mod:`~romap.batch.summary` writes
``summary.json`` and ``summary.csv``.
"""

from __future__ import annotations

from romap.batch.job import LogJob, output_names
from romap.batch.run import run_batch

__all__ = ["LogJob", "output_names", "run_batch"]
