"""Many logs at once: ``romap batch`` maps each log as ``romap map`` does, on a local process
pool (joblib) or a Dask cluster, and writes one summary of them all.

The face is :func:`run_batch`; one log is :func:`romap.batch.task.map_one`, which never raises,
so that one bad log never stops the others.
"""

from romap.batch.run import BatchResult, run_batch
from romap.batch.task import LogOutcome, MapTask, map_one

__all__ = ["BatchResult", "LogOutcome", "MapTask", "map_one", "run_batch"]
