"""Model files of trained labellers: the Labeler's JSON document plus a ``training`` record.

:meth:`romap.labeler.Labeler.to_dict` gives ``format``, ``format_version``, ``params`` (sampling
settings) and ``model`` (templates with fitted sub-models, feature names, weights).
:func:`save_trained` adds, without changing those keys (so :meth:`Labeler.load` reads the file
unchanged):

* ``romap_version``: the version that wrote it;
* ``training``: ``files`` (names of the data files), ``n_hallways``, ``n_segments``, ``features``,
  ``method``, ``sigma``, ``mcmc`` (settings and rounds run, or null), ``pl_weights``,
  ``simulated`` (the simulated training hallways: worlds, seed, data version, weight and how it
  was chosen, hallways and segments used; null without) and the ``command`` that rebuilds the
  file.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from dataclasses import asdict
from pathlib import Path
from typing import Any

from romap import __version__
from romap.evaluation.output import write_result_text
from romap.learning.training import DEFAULT_MCMC, RomapLearner


def training_record(learner: RomapLearner, files: Sequence[str | Path], command: str,
                    simulated: dict[str, Any] | None = None) -> dict[str, Any]:
    """The ``training`` entry of a model file for a fitted learner."""
    result = learner.mcmc_result_
    mcmc = None
    if learner.method == "mcmc" and result is not None:
        settings = asdict(learner.mcmc or DEFAULT_MCMC)
        settings["sigma"] = learner.sigma
        mcmc = {"settings": settings, "chains_per_hallway": learner.mcmc_chains,
                "rounds": result.rounds, "converged": result.converged}
    return {
        "files": [Path(f).name for f in files],
        "n_hallways": learner.n_hallways_,
        "n_segments": learner.n_segments_,
        "features": learner.features,
        "method": learner.method,
        "sigma": learner.sigma,
        "mcmc": mcmc,
        "pl_weights": [float(v) for v in learner.pl_weights_],
        "simulated": simulated,
        "command": command,
    }


def save_trained(learner: RomapLearner, path: str | Path, *, files: Sequence[str | Path],
                 command: str, simulated: dict[str, Any] | None = None) -> None:
    """Write the learner's Labeler document with ``romap_version`` and ``training``, atomically."""
    doc = learner.to_dict()
    doc["romap_version"] = __version__
    doc["training"] = training_record(learner, files, command, simulated)
    write_result_text(path, json.dumps(doc, indent=1) + "\n")


def read_training_record(path: str | Path) -> dict[str, Any]:
    """The ``training`` entry of a model file (empty when the file has none)."""
    from romap.learning.model_schema import read_model_document  # noqa: PLC0415

    doc = read_model_document(path)
    record = doc.get("training", {}) if isinstance(doc, dict) else {}
    return dict(record) if isinstance(record, dict) else {}
