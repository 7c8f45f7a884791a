"""JSON decoding that remembers the line on which every object starts.

The standard decoder gives positions only for syntax errors. To name the line of a bad segment
we run the pure-Python scanner with an object parser that wraps each decoded object in a
:class:`LocatedDict` carrying its first line. Duplicate keys in one object are reported too
(the standard decoder silently keeps the last one).
"""

from __future__ import annotations

import bisect
import json
import json.decoder
import json.scanner
from typing import Any


class LocatedDict(dict):  # type: ignore[type-arg]
    """A decoded JSON object with the 1-based ``line`` on which its ``{`` stands."""

    line: int = 1


class DuplicateKeyError(ValueError):
    """A JSON object repeats a key; ``line`` is the line where the object starts."""

    def __init__(self, key: str, line: int) -> None:
        self.key, self.line = key, line
        super().__init__(f"duplicate key {key!r} in object")


class JsonSyntaxError(ValueError):
    """Text that is not JSON, with the 1-based line where decoding stopped (or None)."""

    def __init__(self, reason: str, line: int | None) -> None:
        self.reason, self.line = reason, line
        super().__init__(reason)


#: Longest integer literal decoded (Python refuses to convert more than 4300 digits anyway).
MAX_INTEGER_DIGITS = 100


def _bounded_int(text: str) -> int:
    if len(text.lstrip("-")) > MAX_INTEGER_DIGITS:
        msg = f"an integer of {len(text.lstrip('-'))} digits (at most {MAX_INTEGER_DIGITS})"
        raise ValueError(msg)
    return int(text)


def _pairs_to_dict(pairs: list[tuple[str, Any]]) -> LocatedDict:
    obj = LocatedDict()
    for key, value in pairs:
        if key in obj:
            raise DuplicateKeyError(key, 0)
        obj[key] = value
    return obj


class _LocatingDecoder(json.JSONDecoder):
    def __init__(self, text: str) -> None:
        super().__init__(object_pairs_hook=_pairs_to_dict, parse_int=_bounded_int)
        self._line_starts = [0] + [i + 1 for i, c in enumerate(text) if c == "\n"]
        self.parse_object = self._parse_object
        self.scan_once = json.scanner.py_make_scanner(self)  # type: ignore[attr-defined]

    def line_of(self, index: int) -> int:
        return bisect.bisect_right(self._line_starts, index)

    def _parse_object(self, s_and_end: tuple[str, int], *args: Any, **kwargs: Any,
                      ) -> tuple[Any, int]:
        line = self.line_of(s_and_end[1] - 1)
        try:
            obj, end = json.decoder.JSONObject(s_and_end, *args, **kwargs)  # type: ignore[attr-defined]
        except DuplicateKeyError as err:
            if err.line == 0:
                err.line = line
            raise
        obj.line = line
        return obj, end


def loads_located(text: str) -> Any:
    """Decode ``text`` like :func:`json.loads`; objects become :class:`LocatedDict`.

    Raises :class:`JsonSyntaxError` (not JSON, too deep) or :class:`DuplicateKeyError`.
    """
    decoder = _LocatingDecoder(text)
    try:
        return decoder.decode(text)
    except json.JSONDecodeError as err:
        raise JsonSyntaxError(f"not valid JSON: {err.msg} (column {err.colno})",
                              err.lineno) from None
    except RecursionError:
        raise JsonSyntaxError("not valid JSON: nested too deeply", None) from None
    except DuplicateKeyError:
        raise
    except ValueError as err:  # e.g. an integer with more digits than Python converts
        raise JsonSyntaxError(f"not valid JSON: {err}", None) from None
