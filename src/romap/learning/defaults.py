"""The default model shipped with romap: ``romap/data/default_model.json``.

Trained on all four shared environments (``a``, ``l``, ``n``, ``u`` of the paper's data) plus
randomised simulated hallways (``training.simulated``: 40 worlds offered, the share chosen by
nested leave-one-environment-out on the four maps) with the ``all`` feature set; the file's
``training.command`` is the exact command that rebuilt it (adoption rule and evidence in
``docs/evaluation.md``).
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path
from typing import Any

from romap.errors import RomapError
from romap.labeler import Labeler
from romap.learning.model_file import read_training_record

DEFAULT_MODEL_FILE = "default_model.json"


def packaged_model_path(file_name: str) -> Path:
    """Where a model file packaged in ``romap/data`` lives."""
    return Path(str(resources.files("romap") / "data" / file_name))


def load_packaged_model(file_name: str, what: str) -> Labeler:
    """The labeller of a packaged model file, ready to ``predict``; ``what`` names it in the
    error when the installation lacks it."""
    path = packaged_model_path(file_name)
    if not path.is_file():
        msg = f"the {what} {path} is missing from this romap installation"
        raise RomapError(msg)
    return Labeler.load(path)


def default_model_path() -> Path:
    """Where the packaged default model lives."""
    return packaged_model_path(DEFAULT_MODEL_FILE)


def default_model() -> Labeler:
    """The packaged default labeller, ready to ``predict``."""
    return load_packaged_model(DEFAULT_MODEL_FILE, "default model")


def default_model_info() -> dict[str, Any]:
    """The default model's ``training`` record (data files, method, rebuild command)."""
    return read_training_record(default_model_path())
