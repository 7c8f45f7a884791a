"""One viewing session: the map file it was started on, its predictions, and safe saves.

The session is the only code of the viewer that touches the file system, and it touches two
paths, both fixed when it starts: the map and its backup (``MAP.json.bak``). A save

* validates every label (``W``, ``D``, ``O`` or null) and segment id before writing anything;
* refuses when another save is running (no waiting: the page says so and the user retries);
* refuses when the file on disk is not the one the page was showing (SHA-256 of its bytes
  differs from the last one read or written: edited elsewhere meanwhile);
* writes the backup of the previous bytes, then the new map, each atomically
  (:mod:`romap.io.atomic`): a reader sees the old file or the whole new one, never a mix.
"""

from __future__ import annotations

import hashlib
import threading
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from romap.errors import InputError, RomapError
from romap.io.atomic import atomic_write_bytes, open_for_reading
from romap.io.json_format import format_json_map, parse_json_map
from romap.labels import LABEL_CODES, UNLABELLED, Label
from romap.segment_map import SegmentMap


class SaveRefusedError(RomapError):
    """A save the session would not do; ``status`` is the HTTP status that reports it."""

    def __init__(self, message: str, status: int) -> None:
        super().__init__(message)
        self.status = status


def read_bytes(path: Path) -> bytes:
    """The file's bytes, OS errors as :class:`InputError`."""
    with open_for_reading(path) as handle:
        try:
            return handle.read()
        except OSError as err:
            raise InputError(path, f"cannot read: {err.strerror}") from err


def fingerprint(data: bytes) -> str:
    """SHA-256 hex digest of a file's bytes: what "the same file" means to a save."""
    return hashlib.sha256(data).hexdigest()


@dataclass
class SaveLog:
    """What the saves of a session changed, for the summary printed when the viewer stops."""

    saves: int = 0
    set_to: Counter = field(default_factory=Counter)
    cleared: int = 0
    changed_ids: set[str] = field(default_factory=set)

    def summary(self, path: Path) -> str:
        """One line: how many saves, how many true labels set (per label) or cleared."""
        if not self.saves:
            return f"no changes saved to {path}"
        per = ", ".join(f"{code} {self.set_to[code]}" for code in LABEL_CODES
                        if self.set_to[code])
        return (f"{self.saves} save(s) to {path}: {len(self.changed_ids)} segment(s) changed, "
                f"{sum(self.set_to.values())} true label(s) set ({per or 'none'}), "
                f"{self.cleared} cleared; previous file kept as {backup_path(path)}")


def backup_path(path: Path) -> Path:
    """Where the previous version of the map is kept: ``MAP.json.bak``."""
    return path.with_name(path.name + ".bak")


class MapSession:
    """The map being viewed: its file, the map as on disk, predictions and suggestions."""

    def __init__(self, path: str | Path, *, predicted: SegmentMap | None = None,
                 suggestions: list[str] | None = None) -> None:
        self.path = Path(path)
        data = read_bytes(self.path)
        text = _decode(self.path, data)
        self.seg_map = parse_json_map(text, self.path)
        self.fingerprint = fingerprint(data)
        self.predicted = predicted if predicted is not None else self.seg_map
        self.suggestions = list(suggestions or [])
        self.save_lock = threading.Lock()
        self.log = SaveLog()
        self._index = {seg_id: i for i, seg_id in enumerate(self.seg_map.ids)}

    def save(self, labels: Any, base: Any) -> dict[str, Any]:
        """Apply ``labels`` (segment id -> code or None) to the file if ``base`` is the
        fingerprint of the file on disk; returns the new fingerprint and what changed."""
        if not self.save_lock.acquire(blocking=False):
            msg = "another save is in progress; nothing was written, try again"
            raise SaveRefusedError(msg, 409)
        try:
            return self._save(labels, base)
        finally:
            self.save_lock.release()

    def _save(self, labels: Any, base: Any) -> dict[str, Any]:
        new = self._parse_labels(labels)
        try:
            on_disk = read_bytes(self.path)
        except InputError as err:
            raise SaveRefusedError(f"{err}; nothing was written", 409) from None
        if fingerprint(on_disk) != self.fingerprint or base != self.fingerprint:
            msg = (f"{self.path} changed on disk since this page loaded it; nothing was "
                   "written. Restart 'romap view' to see the new file (your edits are lost "
                   "unless you note them)")
            raise SaveRefusedError(msg, 409)
        old = self.seg_map.true_labels
        changed = np.flatnonzero(new != old)
        seg_map = self.seg_map.copy()
        seg_map.true_labels = new
        text = format_json_map(seg_map)
        atomic_write_bytes(backup_path(self.path), on_disk)
        data = text.encode("utf-8")
        atomic_write_bytes(self.path, data)
        self.seg_map, self.fingerprint = seg_map, fingerprint(data)
        self.log.saves += 1
        for i in changed:
            self.log.changed_ids.add(seg_map.ids[i])
            if new[i] == UNLABELLED:
                self.log.cleared += 1
            else:
                self.log.set_to[LABEL_CODES[int(new[i])]] += 1
        return {"fingerprint": self.fingerprint, "changed": len(changed),
                "labelled": int(np.sum(new >= 0)), "total": len(new)}

    def _parse_labels(self, labels: Any) -> np.ndarray:
        """The new true-label array; a :class:`SaveRefusedError` (400) for anything malformed."""
        if not isinstance(labels, dict):
            msg = "\"labels\" must be an object mapping segment ids to W, D, O or null"
            raise SaveRefusedError(msg, 400)
        new = self.seg_map.true_labels.copy()
        for seg_id, code in labels.items():
            if seg_id not in self._index:
                raise SaveRefusedError(f"unknown segment id {str(seg_id)[:60]!r}", 400)
            if code is None:
                new[self._index[seg_id]] = UNLABELLED
            elif isinstance(code, str) and code in LABEL_CODES:
                new[self._index[seg_id]] = int(Label.from_code(code))
            else:
                msg = (f"segment {seg_id!r}: label {str(code)[:20]!r} is not one of W, D, O "
                       "or null")
                raise SaveRefusedError(msg, 400)
        return new


def _decode(path: Path, data: bytes) -> str:
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as err:
        raise InputError(path, "not UTF-8 text", data[: err.start].count(b"\n") + 1) from None
