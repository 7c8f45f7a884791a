"""Leave-one-environment-out cross-validation of any estimator over labelled environments.

An environment is a list of hallway maps (one paper ``.map`` file). For every environment the
estimator is fitted on the hallways of all the others and predicts each of its hallways. Any object
with ``fit(maps) -> self`` and ``predict(map) -> SegmentMap | labels`` works (scikit-learn
style); it is made fresh for every fold by a factory ``seed -> estimator``.

Folds run in parallel on forked worker processes (joblib's loky workers where forking is not
safe, see :mod:`romap.evaluation.pool`). Each fold's seed is derived from the base seed, the repeat
index and the held-out environment's *name* (not from worker order), so results do not depend on
the number of jobs.
"""

from __future__ import annotations

import time
import zlib
from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from functools import partial
from pathlib import Path
from typing import Protocol

import numpy as np

from romap.errors import InputError
from romap.io.paper_format import PAPER_UNIT_METRES, read_paper_map
from romap.learning.threads import single_blas_thread
from romap.segment_map import SegmentMap


class Estimator(Protocol):
    """What cross-validation needs of a labeller."""

    def fit(self, maps: Sequence[SegmentMap]) -> object: ...

    def predict(self, seg_map: SegmentMap) -> SegmentMap | np.ndarray: ...


#: Makes a fresh, unfitted estimator from a seed; must be picklable for parallel folds.
EstimatorFactory = Callable[[int], Estimator]


@dataclass(frozen=True)
class Environment:
    """A named environment: its labelled hallway maps."""

    name: str
    hallways: tuple[SegmentMap, ...]

    @property
    def n_segments(self) -> int:
        return sum(len(h) for h in self.hallways)


def load_environments(directory: str | Path, scale: float = PAPER_UNIT_METRES) -> list[Environment]:
    """Every ``*.map`` file of ``directory`` (sorted by name) as an environment of hallways.

    Raises :class:`InputError` when the folder is missing, holds fewer than two maps, or a map
    has unlabelled segments (cross-validation needs the truth).
    """
    folder = Path(directory)
    if not folder.is_dir():
        raise InputError(folder, "no such directory, expected a folder of .map files")
    paths = sorted(folder.glob("*.map"))
    if len(paths) < 2:
        msg = f"found {len(paths)} .map file(s), leave-one-out needs at least 2 environments"
        raise InputError(folder, msg)
    return [environment_from_map(read_paper_map(p, scale), p.stem, p) for p in paths]


def environment_from_map(seg_map: SegmentMap, name: str, path: str | Path | None = None
                         ) -> Environment:
    """Split a labelled map into its hallways; refuse maps with unlabelled segments."""
    if not seg_map.has_truth:
        missing = int(np.sum(seg_map.true_labels < 0))
        raise InputError(path, f"{missing} segment(s) have no true label; evaluation needs all")
    return Environment(name, tuple(seg_map.split_hallways()))


def fold_seed(base_seed: int, repeat: int, fold: str) -> int:
    """A 32-bit seed for one fold, from the base seed, the repeat index and the fold's name."""
    seq = np.random.SeedSequence([int(base_seed) & 0xFFFFFFFF, int(repeat),
                                  zlib.crc32(fold.encode("utf-8"))])
    return int(seq.generate_state(1)[0])


@dataclass
class FoldResult:
    """Predictions of one method on one held-out environment for one repeat."""

    method: str
    repeat: int
    fold: str
    seed: int
    true: list[np.ndarray]
    predicted: list[np.ndarray]
    fit_seconds: float
    predict_seconds: float
    chosen: str | None = None

    @property
    def seconds(self) -> float:
        return self.fit_seconds + self.predict_seconds


@dataclass
class CVResult:
    """All fold results of a cross-validation run, in a fixed (method, repeat, fold) order."""

    methods: list[str]
    environments: list[str]
    n_repeats: int
    base_seed: int
    folds: list[FoldResult] = field(default_factory=list)

    def of(self, method: str, repeat: int | None = None) -> list[FoldResult]:
        """The fold results of one method (and one repeat if given), in environment order."""
        return [f for f in self.folds
                if f.method == method and (repeat is None or f.repeat == repeat)]


def _labels_of(prediction: SegmentMap | np.ndarray, n: int, method: str) -> np.ndarray:
    labels = prediction.labels if isinstance(prediction, SegmentMap) else prediction
    labels = np.asarray(labels, dtype=np.int8).ravel()
    if labels.size != n:
        msg = f"method {method!r} predicted {labels.size} labels for {n} segments"
        raise ValueError(msg)
    return labels


def run_fold(method: str, factory: EstimatorFactory, environments: Sequence[Environment],
             test: int, repeat: int, *, base_seed: int) -> FoldResult:
    """Fit a fresh estimator on every environment but ``test`` and label ``test``'s hallways."""
    held_out = environments[test]
    seed = fold_seed(base_seed, repeat, held_out.name)
    train = [h for i, env in enumerate(environments) if i != test for h in env.hallways]
    estimator = factory(seed)
    with single_blas_thread():
        start = time.perf_counter()
        estimator.fit(train)
        fitted = time.perf_counter()
        predicted = [_labels_of(estimator.predict(h), len(h), method) for h in held_out.hallways]
        done = time.perf_counter()
    chosen = getattr(estimator, "chosen_", None)
    return FoldResult(method, repeat, held_out.name, seed,
                      [h.true_labels.copy() for h in held_out.hallways], predicted,
                      fitted - start, done - fitted, None if chosen is None else str(chosen))


def cross_validate(methods: Mapping[str, EstimatorFactory], environments: Sequence[Environment],
                   *, n_repeats: int = 1, base_seed: int = 0, jobs: int = 1,
                   progress: bool = False, scheduler: str | None = None) -> CVResult:
    """Leave-one-environment-out CV of every method, ``n_repeats`` times with different seeds.

    Args:
        methods: name -> estimator factory; every method sees exactly the same folds.
        environments: at least two labelled environments.
        n_repeats: repetitions with different fold seeds (mean and spread over seeds).
        base_seed: seed from which every fold seed is derived (:func:`fold_seed`).
        jobs: worker processes (1 = run in this process); results do not depend on it.
        progress: show a tqdm bar on stderr.
        scheduler: a Dask cluster for the folds (``"local"`` or a scheduler's address), None
            for the local pool (see :mod:`romap.evaluation.pool`).
    """
    if len(environments) < 2:
        msg = f"leave-one-out needs at least 2 environments, got {len(environments)}"
        raise ValueError(msg)
    tasks = [(name, factory, rep, test) for name, factory in methods.items()
             for rep in range(n_repeats) for test in range(len(environments))]
    result = CVResult(list(methods), [e.name for e in environments], n_repeats, base_seed)
    outputs = _run_tasks(tasks, environments, base_seed, jobs, scheduler)
    if progress:
        from tqdm import tqdm  # noqa: PLC0415 - only needed with a progress bar

        outputs = iter(tqdm(outputs, total=len(tasks), desc="folds", unit="fold"))
    result.folds = list(outputs)
    return result


def _run_task(task: tuple[str, EstimatorFactory, int, int], environments: Sequence[Environment],
              base_seed: int) -> FoldResult:
    name, factory, repeat, test = task
    return run_fold(name, factory, environments, test, repeat, base_seed=base_seed)


#: Modules forked evaluation workers start with (imported once in the parent): the RO-Map
#: learner, model and sampler, which every worker would otherwise import again.
PRELOAD = ("romap.learning.training",)


def _run_tasks(tasks: list[tuple[str, EstimatorFactory, int, int]],
               environments: Sequence[Environment], base_seed: int, jobs: int,
               scheduler: str | None = None) -> Iterator[FoldResult]:
    from romap.evaluation.pool import run_in_order  # noqa: PLC0415

    return run_in_order(partial(_run_task, environments=environments, base_seed=base_seed),
                        tasks, jobs, preload=PRELOAD, scheduler=scheduler)
