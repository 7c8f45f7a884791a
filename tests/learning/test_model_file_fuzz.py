"""Fuzzing the model-file reader: any edit of a model document gives a Labeler whose settings are
in range, or one InputError line naming the file; never another exception."""

from __future__ import annotations

import copy
import json
from pathlib import Path
from typing import Any

from hypothesis import given
from hypothesis import strategies as st

from romap.errors import InputError
from romap.labeler import Labeler
from romap.learning.defaults import default_model_path
from romap.limits import MAX_CHAIN_SWEEPS, MAX_SEED, check_sampler_sizes
from tests.fuzzing import fuzz, scratch_file

DOC = json.loads(Path(default_model_path()).read_text())
JSON_VALUES = st.recursive(
    st.none() | st.booleans() | st.integers() | st.floats() | st.text(max_size=4)
    | st.sampled_from([0, -1, 0.0, -0.0, 1e308, 10**30, 2**32, "numpy", "auto"]),
    lambda inner: st.lists(inner, max_size=3) | st.dictionaries(st.text(max_size=3), inner,
                                                                max_size=3),
    max_leaves=6)


def _paths(value: Any, prefix: tuple = ()) -> list[tuple]:
    out = [prefix]
    if isinstance(value, dict):
        for key, sub in value.items():
            out += _paths(sub, (*prefix, key))
    elif isinstance(value, list):
        for i, sub in enumerate(value[:3]):  # histograms are long: their first bins suffice
            out += _paths(sub, (*prefix, i))
    return out


PATHS = [p for p in _paths(DOC) if p]


def _edit(doc: dict, path: tuple, action: str, value: Any) -> None:
    parent = doc
    for key in path[:-1]:
        parent = parent[key]
    last = path[-1]
    if action == "replace":
        parent[last] = value
    elif action == "delete":
        del parent[last]
    elif isinstance(parent, dict):
        parent[f"extra{value!r}"[:20]] = value
    elif isinstance(parent, list):
        parent.append(value)
    else:
        raise TypeError("an earlier edit replaced the parent by a scalar")


def _check(text: str) -> None:
    path = scratch_file("model.json")
    path.write_text(text, encoding="utf-8", errors="surrogatepass")
    try:
        labeler = Labeler.load(path)
    except InputError as err:
        assert str(err).startswith(f"{path}:") and "\n" not in str(err)
        return
    assert check_sampler_sizes(labeler.n_chains, labeler.n_sweeps, labeler.burn_in) is None
    assert labeler.n_chains * labeler.n_sweeps <= MAX_CHAIN_SWEEPS
    assert 0 <= labeler.seed <= MAX_SEED


@fuzz()
@given(edits=st.lists(st.tuples(st.sampled_from(PATHS),
                                st.sampled_from(["replace", "delete", "add"]), JSON_VALUES),
                      min_size=1, max_size=3))
def test_edited_model_files_load_in_range_or_fail_in_one_line(edits: list) -> None:
    doc = copy.deepcopy(DOC)
    for path, action, value in edits:
        try:
            _edit(doc, path, action, value)
        except (KeyError, IndexError, TypeError):
            continue  # an earlier edit removed or replaced the parent
    _check(json.dumps(doc))


@fuzz(0.5)
@given(text=st.text(max_size=200))
def test_arbitrary_text_as_a_model_file(text: str) -> None:
    _check(text)
