"""The strict reader of model files: every key known, every number range-checked.

A model file is JSON written by :meth:`romap.labeler.Labeler.save` or ``romap train``. Like the
map readers, :func:`read_model_document` refuses what it does not understand (unknown keys,
booleans where numbers belong, integers of thousands of digits, nesting thousands deep) and
every number outside its range, with a one-line :class:`~romap.errors.InputError` naming the
file and the key (``params.n_chains``, ``model.templates[3].params.std``). Sampler sizes are
bounded here (:mod:`romap.limits`) because they decide how much memory labelling takes.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

from romap.errors import InputError
from romap.io.atomic import read_text
from romap.io.json_lines import DuplicateKeyError, JsonSyntaxError, loads_located
from romap.limits import MAX_EXACT_STATES, MAX_SEED, check_sampler_sizes

FORMAT_NAME = "romap-model"
FORMAT_VERSION = 1
TOP_KEYS = frozenset({"format", "format_version", "params", "model", "romap_version",
                      "training"})
PARAM_KEYS = ("features", "sigma", "n_chains", "n_sweeps", "burn_in", "seed", "backend",
              "start", "anneal", "n_temps", "min_beta", "swap_every", "block_every", "decision",
              "exact_states", "max_mcse", "max_sweeps", "block_moves")
#: Sampler settings (romap.inference) with their ranges: sweeps and replicas stay bounded.
MAX_TEMPS = 64
_SAMPLER_INTS = {"anneal": (0, 10**6), "n_temps": (1, MAX_TEMPS), "swap_every": (1, 10**6),
                 "block_every": (0, 10**6), "exact_states": (0, MAX_EXACT_STATES),
                 "max_sweeps": (1, 10**7)}
MODEL_KEYS = frozenset({"templates", "feature_names", "weights"})
BACKENDS = ("auto", "numba", "numpy")

#: Largest magnitude of any number in a model file, and of a weight.
MAX_NUMBER = 1e12
MAX_WEIGHT = 1e6
#: Keys whose values are scales (standard deviations, bin widths, degrees of freedom).
SCALE_KEYS = frozenset({"std", "width", "nu"})
MIN_SCALE, MAX_SCALE = 1e-9, 1e9
MAX_SIGMA = 1e6


def is_int(value: object) -> bool:
    """An integer that is not a boolean (JSON ``true`` decodes to Python ``True == 1``)."""
    return isinstance(value, int) and not isinstance(value, bool)


def is_number(value: object) -> bool:
    return isinstance(value, int | float) and not isinstance(value, bool)


def read_model_document(path: str | Path) -> dict[str, Any]:
    """The checked JSON document of a model file (templates are checked by the caller against
    fresh templates with :func:`check_template_params`)."""
    try:
        doc = loads_located(read_text(path))
    except JsonSyntaxError as err:
        raise InputError(path, err.reason, err.line) from None
    except DuplicateKeyError as err:
        raise InputError(path, f"duplicate key {err.key!r} in object", err.line) from None
    if not isinstance(doc, dict) or doc.get("format") != FORMAT_NAME:
        raise InputError(path, f"not a romap model file (expected \"format\": "
                         f"\"{FORMAT_NAME}\")")
    _check_keys(path, doc, TOP_KEYS, "the model file")
    version = doc.get("format_version")
    if not is_int(version) or version != FORMAT_VERSION:
        shown = "missing" if version is None else _show(version)
        raise InputError(path, f"format_version: unsupported version {shown}, "
                         f"this romap reads version {FORMAT_VERSION}")
    for key in ("params", "model"):
        if not isinstance(doc.get(key), dict):
            raise InputError(path, f"{key}: expected an object, got {_kind(doc.get(key))}")
    if "training" in doc and not isinstance(doc["training"], dict | None):
        raise InputError(path, f"training: expected an object, got {_kind(doc['training'])}")
    check_params(path, doc["params"])
    _check_model(path, doc["model"])
    return doc


def check_params(path: str | Path | None, params: dict[str, Any]) -> None:
    """Refuse unknown keys and values out of range in a model file's ``params``."""
    _check_keys(path, params, frozenset(PARAM_KEYS), "params")
    for key in ("n_chains", "n_sweeps", "burn_in", "seed"):
        if key in params and not is_int(params[key]):
            raise InputError(path, f"params.{key}: expected an integer, got "
                             f"{_show(params[key])}")
    if "seed" in params and not 0 <= params["seed"] <= MAX_SEED:
        raise InputError(path, f"params.seed: expected an integer in 0..{MAX_SEED}, got "
                         f"{_show(params['seed'])}")
    sizes = (params.get("n_chains", 4), params.get("n_sweeps", 1000), params.get("burn_in", 200))
    problem = check_sampler_sizes(*sizes, names=("params.n_chains", "params.n_sweeps",
                                                 "params.burn_in"))
    if problem is not None:
        raise InputError(path, problem)
    if "sigma" in params:
        sigma = params["sigma"]
        if not (is_number(sigma) and 0 < sigma <= MAX_SIGMA):
            raise InputError(path, f"params.sigma: expected a number in (0, {MAX_SIGMA:g}], got "
                             f"{_show(sigma)}")
    features = params.get("features", "all")
    if not (isinstance(features, str) or (isinstance(features, list) and features
                                          and all(isinstance(f, str) for f in features))):
        raise InputError(path, f"params.features: expected a name or a list of names, got "
                         f"{_show(features)}")
    for key, (lo, hi) in _SAMPLER_INTS.items():
        if key in params and not (is_int(params[key]) and lo <= params[key] <= hi):
            raise InputError(path, f"params.{key}: expected an integer in {lo}..{hi}, got "
                             f"{_show(params[key])}")
    if "min_beta" in params and not (is_number(params["min_beta"])
                                     and 0 < params["min_beta"] <= 1):
        raise InputError(path, f"params.min_beta: expected a number in (0, 1], got "
                         f"{_show(params['min_beta'])}")
    if "max_mcse" in params and not (is_number(params["max_mcse"])
                                     and 0 <= params["max_mcse"] <= 0.5):
        raise InputError(path, f"params.max_mcse: expected a number in [0, 0.5], got "
                         f"{_show(params['max_mcse'])}")
    from romap.inference.block_moves import BLOCK_MOVES  # noqa: PLC0415
    from romap.inference.gibbs import DECISIONS  # noqa: PLC0415  (numba: only for model files)
    from romap.inference.starts import STARTS  # noqa: PLC0415

    for key, choices, default in (("start", STARTS, "random"), ("decision", DECISIONS, "counts"),
                                  ("block_moves", BLOCK_MOVES, "all")):
        if params.get(key, default) not in choices:
            raise InputError(path, f"params.{key}: expected one of {', '.join(choices)}, got "
                             f"{_show(params[key])}")
    if params.get("backend", "auto") not in BACKENDS:
        raise InputError(path, f"params.backend: expected one of {', '.join(BACKENDS)}, got "
                         f"{_show(params['backend'])}")


def _check_model(path: str | Path, model: dict[str, Any]) -> None:
    _check_keys(path, model, MODEL_KEYS, "model")
    for key in ("templates", "weights"):
        if not isinstance(model.get(key), list):
            raise InputError(path, f"model.{key}: expected a list, got {_kind(model.get(key))}")
    for i, weight in enumerate(model["weights"]):
        if not (is_number(weight) and math.isfinite(weight) and abs(weight) <= MAX_WEIGHT):
            raise InputError(path, f"model.weights[{i}]: expected a finite number of at most "
                             f"{MAX_WEIGHT:g} in magnitude, got {_show(weight)}")
    names = model.get("feature_names", [])
    if not (isinstance(names, list) and all(isinstance(n, str) for n in names)):
        raise InputError(path, "model.feature_names: expected a list of names")
    for i, entry in enumerate(model["templates"]):
        where = f"model.templates[{i}]"
        if not isinstance(entry, dict):
            raise InputError(path, f"{where}: expected an object, got {_kind(entry)}")
        _check_keys(path, entry, frozenset({"name", "params"}), where)
        if not isinstance(entry.get("name"), str) or not isinstance(entry.get("params"), dict):
            raise InputError(path, f"{where}: expected a \"name\" string and a \"params\" object")


def check_template_params(path: str | Path | None, expected: Any, got: Any, where: str) -> None:
    """Refuse ``got`` (a template's params in a file) unless it has the structure of
    ``expected`` (a fresh template's): the same keys, list lengths and kinds of leaves, every
    number finite and in range, scales (``std``, ``width``, ``nu``) positive."""
    if isinstance(expected, dict):
        if not isinstance(got, dict):
            raise InputError(path, f"{where}: expected an object, got {_kind(got)}")
        _check_keys(path, got, frozenset(expected), where, required=True)
        for key in expected:
            sub = f"{where}.{key}"
            check_template_params(path, expected[key], got[key], sub)
            if key in SCALE_KEYS and not MIN_SCALE <= got[key] <= MAX_SCALE:
                raise InputError(path, f"{sub}: expected a scale in [{MIN_SCALE:g}, "
                                 f"{MAX_SCALE:g}], got {_show(got[key])}")
    elif isinstance(expected, list):
        if not isinstance(got, list) or len(got) != len(expected):
            n = len(got) if isinstance(got, list) else _kind(got)
            raise InputError(path, f"{where}: expected a list of {len(expected)} entries, got "
                             f"{n}")
        for k, (e, g) in enumerate(zip(expected, got, strict=True)):
            check_template_params(path, e, g, f"{where}[{k}]")
    elif is_number(expected):
        if not (is_number(got) and math.isfinite(got) and abs(got) <= MAX_NUMBER):
            raise InputError(path, f"{where}: expected a finite number of at most "
                             f"{MAX_NUMBER:g} in magnitude, got {_show(got)}")
    elif type(got) is not type(expected):
        raise InputError(path, f"{where}: expected {_kind(expected)}, got {_kind(got)}")


def _check_keys(path: str | Path | None, obj: dict[str, Any], known: frozenset[str],
                where: str, *, required: bool = False) -> None:
    unknown = sorted(set(obj) - known)
    if unknown:
        raise InputError(path, f"{where}: unknown key {unknown[0]!r}, expected some of "
                         f"{', '.join(sorted(known))}")
    missing = sorted(known - set(obj)) if required else []
    if missing:
        raise InputError(path, f"{where}: missing key {missing[0]!r}")


def _kind(value: object) -> str:
    names = {dict: "an object", list: "a list", str: "a string", bool: "a boolean",
             type(None): "null", int: "an integer", float: "a number"}
    return names.get(type(value), type(value).__name__)


def _show(value: object, limit: int = 40) -> str:
    text = repr(value) if not is_int(value) or abs(value) < 10**30 else "a huge integer"
    return text if len(text) <= limit else text[: limit - 3] + "..."
