"""The three object classes of an RO-Map and their one-letter codes."""

from __future__ import annotations

from enum import IntEnum

import numpy as np

#: Integer stored in label arrays for "no label known".
UNLABELLED = -1


class Label(IntEnum):
    """Object class of a line segment; the integer value indexes arrays of size 3."""

    WALL = 0
    DOOR = 1
    OTHER = 2

    @property
    def code(self) -> str:
        """One-letter code used in files: W, D or O."""
        return "WDO"[self.value]

    @classmethod
    def from_code(cls, code: str) -> Label:
        """Parse ``W``/``D``/``O`` (case-insensitive); raise ``ValueError`` otherwise."""
        index = "WDO".find(code.strip().upper()) if len(code.strip()) == 1 else -1
        if index < 0:
            msg = f"unknown label {code!r}, expected one of W, D, O"
            raise ValueError(msg)
        return cls(index)


N_LABELS = len(Label)
LABEL_CODES = tuple(label.code for label in Label)


def codes_to_array(codes: list[str | None]) -> np.ndarray:
    """Label codes (or None) to an int8 array, ``UNLABELLED`` for None."""
    return np.array(
        [UNLABELLED if c is None else int(Label.from_code(c)) for c in codes], dtype=np.int8
    )


def array_to_codes(labels: np.ndarray) -> list[str | None]:
    """Inverse of :func:`codes_to_array`."""
    return [None if int(v) < 0 else LABEL_CODES[int(v)] for v in labels]
