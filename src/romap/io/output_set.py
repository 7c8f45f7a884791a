"""A run's output files written as one unit: all of them appear, or the old set stays whole.

Writers put every file under :meth:`OutputSet.path` (a hidden staging folder beside the
targets, on the same file system); :meth:`OutputSet.commit` then moves them into place in one
short step. A run that fails or is killed before that step leaves the previous files untouched,
and its staging folder is removed by the next run in that folder.

For an output *folder* (``romap map --out DIR``) the set also keeps a manifest,
``DIR/.romap-manifest.json``, of the files romap wrote there: the next run removes them (so a
reused folder never mixes the files of two runs), refuses to replace files romap did not write
unless ``force``, and holds a lock (``DIR/.romap-lock``) so that two runs on one folder do not
interleave. A folder the run created is removed again when the run fails.
"""

from __future__ import annotations

import contextlib
import dataclasses
import fcntl
import json
import os
import shutil
import tempfile
from pathlib import Path
from types import TracebackType

from romap.errors import InputError
from romap.io.atomic import atomic_write_text, process_alive, temporary_owner

MANIFEST = ".romap-manifest.json"
LOCK = ".romap-lock"
STAGING_PREFIX = ".romap-staging-"


class OutputSet:
    """Files of one run, staged and then committed together.

    Args:
        folder: the output folder of a run that owns a folder (manifest, lock, clean-up of the
            previous run's files), or None for single files in any folder (``--out x.json
            --plot x.png``).
        force: replace files in ``folder`` that romap did not write.
    """

    def __init__(self, folder: str | Path | None = None, *, force: bool = False) -> None:
        self.folder = None if folder is None else Path(folder)
        self.force = force
        self._targets: dict[Path, Path] = {}  # target -> staged file
        self._staging: dict[Path, Path] = {}  # parent folder -> staging folder
        self._lock_fd: int | None = None
        self._created: list[Path] = []
        self._committed = False

    # ----- context -----------------------------------------------------------------------
    def __enter__(self) -> OutputSet:
        if self.folder is not None:
            self._created = _make_dirs(self.folder)
            self._lock_fd = _lock(self.folder)
            clean_stale(self.folder)
        return self

    def __exit__(self, kind: type[BaseException] | None, err: BaseException | None,
                 tb: TracebackType | None) -> None:
        self._close()
        if isinstance(err, InputError) and err.path is not None:
            final = self._unstaged_name(err.path)
            if final != err.path:  # name the file the user asked for, not its staged copy
                raise InputError(final, err.reason, err.line) from None

    def _unstaged_name(self, path: str) -> str:
        for parent, staging in self._staging.items():
            path = path.replace(f"{staging}{os.sep}", f"{parent}{os.sep}")
        return path

    def _close(self) -> None:
        for staging in self._staging.values():
            shutil.rmtree(staging, ignore_errors=True)
        if self._lock_fd is not None:
            if self.folder is not None:
                (self.folder / LOCK).unlink(missing_ok=True)
            os.close(self._lock_fd)
            self._lock_fd = None
        if not self._committed:
            for folder in reversed(self._created):  # a failed run leaves no empty folder
                with contextlib.suppress(OSError):
                    folder.rmdir()

    # ----- writing -----------------------------------------------------------------------
    def path(self, target: str | Path) -> Path:
        """Where to write ``target`` now (same name, in a staging folder beside it)."""
        target = Path(self.folder / target if self.folder is not None else target)
        if target in self._targets:
            return self._targets[target]
        parent = target.parent
        if parent not in self._staging:
            if self.folder is None:
                _make_dirs(parent)
                clean_stale(parent)
            try:
                staging = Path(tempfile.mkdtemp(prefix=f"{STAGING_PREFIX}{os.getpid()}-",
                                                dir=parent))
            except OSError as err:
                raise InputError(parent, f"cannot write: {err.strerror or err}") from None
            self._staging[parent] = staging
        self._targets[target] = self._staging[parent] / target.name
        return self._targets[target]

    def staging_folder(self) -> Path:
        """A folder to write the whole set into (for writers that take an output folder);
        every file found in it at :meth:`commit` belongs to the set."""
        if self.folder is None:
            msg = "staging_folder() needs an OutputSet with a folder"
            raise ValueError(msg)
        self.path(MANIFEST)  # creates the staging folder of self.folder
        del self._targets[self.folder / MANIFEST]
        return self._staging[self.folder]

    def _adopt_staged(self) -> None:
        """Every file in the staging folders belongs to the set (a writer may add files beside
        the one it was given, as pages of a large picture)."""
        for parent, staging in self._staging.items():
            for staged in sorted(staging.rglob("*")):
                if staged.is_file() and temporary_owner(staged.name) is None:
                    self._targets.setdefault(parent / staged.relative_to(staging), staged)

    def target_of(self, staged: str | Path) -> Path:
        """The final name of a file written at ``staged`` (itself when it is not staged)."""
        staged = Path(staged)
        for target, where in self._targets.items():
            if where == staged:
                return target
        for parent, staging in self._staging.items():
            if staged.is_relative_to(staging):
                return parent / staged.relative_to(staging)
        return staged

    def final_paths(self, record: object, fields: tuple[str, ...]) -> object:
        """A copy of the dataclass ``record`` with its path ``fields`` (None left alone) turned
        into final names (:meth:`target_of`), for reports printed after :meth:`commit`."""
        changes = {f: self.target_of(getattr(record, f)) for f in fields
                   if getattr(record, f) is not None}
        return dataclasses.replace(record, **changes)  # type: ignore[type-var]

    @property
    def targets(self) -> list[Path]:
        return list(self._targets)

    def commit(self) -> None:
        """Move every staged file into place; in a folder, remove the previous run's files and
        write the new manifest. Files that were asked for but not written are an error."""
        self._adopt_staged()
        missing = [t for t, staged in self._targets.items() if not staged.exists()]
        if missing:
            raise InputError(missing[0], "was not written (internal error); nothing replaced")
        old = _read_manifest(self.folder) if self.folder is not None else []
        if self.folder is not None:
            self._refuse_foreign(old)
            _write_manifest(self.folder, sorted(set(old) | set(self._names())), complete=False)
        try:
            for target, staged in self._targets.items():
                target.parent.mkdir(parents=True, exist_ok=True)
                staged.replace(target)
            if self.folder is not None:
                for name in set(old) - set(self._names()):
                    (self.folder / name).unlink(missing_ok=True)
                _write_manifest(self.folder, self._names(), complete=True)
        except OSError as err:
            raise InputError(err.filename or self.folder, f"cannot write: {err.strerror}") from err
        self._committed = True

    def _names(self) -> list[str]:
        assert self.folder is not None
        return sorted(str(t.relative_to(self.folder)) for t in self._targets)

    def _refuse_foreign(self, old: list[str]) -> None:
        assert self.folder is not None
        if self.force:
            return
        for name in self._names():
            if (self.folder / name).exists() and name not in old:
                raise InputError(self.folder / name, "exists and was not written by romap in "
                                 "this folder; use --force to replace it, or another --out")


def clean_stale(folder: Path) -> None:
    """Remove staging folders and hidden temporary files of runs that are no longer alive."""
    with contextlib.suppress(OSError):
        for entry in folder.iterdir():
            pid = _owner_pid(entry.name)
            if pid is None or _alive(pid):
                continue
            if entry.is_dir():
                shutil.rmtree(entry, ignore_errors=True)
            else:
                entry.unlink(missing_ok=True)


def _owner_pid(name: str) -> int | None:
    """The process id in a staging folder's or atomic temporary file's name, or None."""
    if name.startswith(STAGING_PREFIX):
        pid = name[len(STAGING_PREFIX):].split("-", 1)[0]
        return int(pid) if pid.isdigit() else None
    return temporary_owner(name)


def _alive(pid: int) -> bool:
    return pid == os.getpid() or process_alive(pid)


def _make_dirs(folder: Path) -> list[Path]:
    """Create ``folder`` and missing parents; the folders created, outermost first."""
    missing = [p for p in (folder, *folder.parents) if not p.exists()][::-1]
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as err:
        raise InputError(folder, f"cannot create output folder: {err.strerror or err}") from None
    if not folder.is_dir():
        raise InputError(folder, "is not a folder")
    return missing


def _lock(folder: Path) -> int:
    """An exclusive lock on ``folder`` (released when the process ends, even by kill -9)."""
    path = folder / LOCK
    while True:
        try:
            fd = os.open(path, os.O_RDWR | os.O_CREAT, 0o644)
        except OSError as err:
            raise InputError(folder, f"cannot write: {err.strerror or err}") from None
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            os.close(fd)
            raise InputError(folder, "another romap run is writing to this folder; wait for it "
                             "or choose another --out") from None
        try:
            same = os.fstat(fd).st_ino == path.stat().st_ino
        except FileNotFoundError:
            same = False
        if same:  # not a lock file the previous holder unlinked while we opened it
            return fd
        os.close(fd)


def _read_manifest(folder: Path) -> list[str]:
    """Names romap wrote in ``folder`` last time (empty without a manifest). A manifest that
    is not ours is refused rather than trusted to say what may be deleted."""
    path = folder / MANIFEST
    if not path.exists():
        return []
    try:
        doc = json.loads(path.read_text(encoding="utf-8"))
        names = doc["files"]
        if not (isinstance(names, list) and all(isinstance(n, str) for n in names)):
            raise TypeError
    except (OSError, ValueError, KeyError, TypeError):
        raise InputError(path, "is not a romap output manifest; remove it or choose another "
                         "--out") from None
    return [n for n in names if _inside(folder, n)]


def _inside(folder: Path, name: str) -> bool:
    """Whether ``name`` is a plain relative path that stays inside ``folder``."""
    parts = Path(name).parts
    return bool(parts) and not Path(name).is_absolute() and ".." not in parts


def _write_manifest(folder: Path, names: list[str], *, complete: bool) -> None:
    doc = {"format": "romap-output-manifest", "complete": complete, "files": names}
    atomic_write_text(folder / MANIFEST, json.dumps(doc, indent=1) + "\n")
