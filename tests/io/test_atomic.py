"""Atomic writes: whole file or old file, no temporary left behind, normal permissions."""

from __future__ import annotations

import os
import stat
from pathlib import Path

import pytest

from romap.errors import InputError
from romap.io import atomic
from romap.io.atomic import atomic_write_bytes, atomic_write_text


def test_new_file_gets_umask_permissions(tmp_path: Path) -> None:
    old = os.umask(0o027)
    try:
        atomic_write_text(tmp_path / "new.txt", "x")
    finally:
        os.umask(old)
    assert stat.S_IMODE((tmp_path / "new.txt").stat().st_mode) == 0o640


def test_replaced_file_keeps_permissions_and_creates_folders(tmp_path: Path) -> None:
    target = tmp_path / "a" / "b" / "f.bin"
    atomic_write_bytes(target, b"one")
    target.chmod(0o600)
    atomic_write_bytes(target, b"two")
    assert target.read_bytes() == b"two"
    assert stat.S_IMODE(target.stat().st_mode) == 0o600


def test_failure_keeps_old_file_and_removes_temporary(tmp_path: Path,
                                                      monkeypatch: pytest.MonkeyPatch) -> None:
    target = tmp_path / "f.txt"
    atomic_write_text(target, "old")

    def boom(fd: int) -> None:
        raise OSError("disk full")

    monkeypatch.setattr(atomic.os, "fsync", boom)
    with pytest.raises(InputError, match=r"f.txt: cannot write: disk full"):
        atomic_write_text(target, "new")
    assert target.read_text() == "old"
    assert [p.name for p in tmp_path.iterdir()] == ["f.txt"]


def test_unwritable_target_is_an_input_error(tmp_path: Path) -> None:
    blocker = tmp_path / "file"
    blocker.write_text("x")
    with pytest.raises(InputError, match=r"cannot write"):
        atomic_write_text(blocker / "sub" / "out.json", "data")
    (tmp_path / "dir.json").mkdir()
    with pytest.raises(InputError, match=r"dir.json: cannot write"):
        atomic_write_text(tmp_path / "dir.json", "data")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["dir.json", "file"]


def test_read_text_drops_a_byte_order_mark(tmp_path: Path) -> None:
    path = tmp_path / "excel.csv"
    path.write_bytes(b"\xef\xbb\xbfid,x1\n")
    assert atomic.read_text(path) == "id,x1\n"
