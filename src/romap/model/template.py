"""Clique templates: named groups of features with shared weights.

A template turns a labelled hallway (:class:`~romap.model.view.LabelView`) into a few feature
values, summed over all the cliques it generates. To add one, subclass :class:`Template`:

1. set ``name`` and return the feature names from :meth:`feature_names`;
2. estimate any generative sub-model from training hallways in :meth:`fit` (true labels);
3. compute the summed features of a full labelling in :meth:`full`;
4. optionally override :meth:`local` to return only the part of the features that can depend on
   one label ``y_k`` (the default, ``full``, is always correct, just slower);
5. optionally :meth:`get_params`/:meth:`set_params` for saving fitted sub-models.

Then pass an instance to :class:`~romap.model.model.RomapModel` (or register it with
:func:`register_template` to make it loadable by name). Custom templates run on the numpy
sampler; the built-in ones also have a numba kernel (``kernel_slot`` is their position in the
kernel's fixed feature layout). See ``docs/model.md`` and ``tests/model/test_custom_template.py``.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from typing import ClassVar

import numpy as np

from romap.errors import RomapError
from romap.model.view import LabelView

_REGISTRY: dict[str, type[Template]] = {}


class Template(ABC):
    """Base class of clique templates (see the module docstring)."""

    name: ClassVar[str] = ""
    #: Start of this template's features in the numba kernel's layout, None if unsupported.
    kernel_slot: ClassVar[int | None] = None
    #: True when the features read the Wall objects (so the sampler must maintain them).
    wall_dependent: ClassVar[bool] = False
    #: True when :meth:`fit` must run before the features can be computed.
    needs_fit: ClassVar[bool] = False
    #: True for log-likelihood features: their weights are kept >= 0 when learning, since a
    #: negative weight on an unbounded-below log-likelihood rewards arbitrarily bad fits.
    log_likelihood: ClassVar[bool] = False

    def __init__(self) -> None:
        self.fitted = not self.needs_fit

    @abstractmethod
    def feature_names(self) -> list[str]:
        """Names of the features, in the order :meth:`full` returns them."""

    def fit(self, views: list[LabelView]) -> None:
        """Estimate sub-models from hallways labelled with their true labels."""
        self.fitted = True

    @abstractmethod
    def full(self, view: LabelView) -> np.ndarray:
        """Features summed over all cliques of the hallway."""

    def local(self, view: LabelView, k: int) -> np.ndarray:
        """Any part of :meth:`full` that contains every dependence on ``y_k``.

        ``full(view) - local(view, k)`` must not change when only ``y_k`` changes.
        """
        return self.full(view)

    def get_params(self) -> dict:
        """Fitted sub-model parameters as a JSON-able dict."""
        return {}

    def set_params(self, params: dict) -> None:
        """Restore what :meth:`get_params` returned."""
        self.fitted = True

    def check_fitted(self) -> None:
        """Raise a clear error when the sub-models have not been estimated."""
        if not self.fitted:
            msg = f"template {self.name!r} is not fitted: call fit() on labelled maps first"
            raise RomapError(msg)

    @property
    def n_features(self) -> int:
        return len(self.feature_names())


def register_template(cls: type[Template]) -> type[Template]:
    """Class decorator: make a template constructible by name (for feature sets and loading)."""
    if not cls.name:
        msg = f"template class {cls.__name__} has no name"
        raise ValueError(msg)
    _REGISTRY[cls.name] = cls
    return cls


def template_by_name(name: str) -> Template:
    """A fresh template of the registered class ``name``."""
    try:
        return _REGISTRY[name]()
    except KeyError:
        known = ", ".join(sorted(_REGISTRY))
        msg = f"unknown template {name!r}, known: {known}"
        raise RomapError(msg) from None


def registered_templates() -> list[str]:
    """Names of all registered templates."""
    return sorted(_REGISTRY)
