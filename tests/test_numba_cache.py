"""The numba cache location when the package folder and the home folder are read-only."""

from __future__ import annotations

from pathlib import Path

import numba
import pytest

from romap import numba_cache


def test_numba_choice_kept_when_package_or_home_is_writable(monkeypatch, tmp_path) -> None:
    monkeypatch.setattr(numba.config, "CACHE_DIR", "")
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    package = numba_cache.PACKAGE_DIR / "inference" / "__pycache__"
    assert numba_cache.choose_cache_dir(lambda p: True) is None
    assert numba_cache.choose_cache_dir(lambda p: p != package) is None  # home: numba's own
    assert numba_cache.user_cache_dir() == tmp_path / "numba"


def test_temporary_folder_when_nothing_is_writable(monkeypatch) -> None:
    monkeypatch.setattr(numba.config, "CACHE_DIR", "")
    forced = numba_cache.choose_cache_dir(lambda p: False)
    assert forced is not None and forced.name.startswith("romap-numba-cache-")
    monkeypatch.setattr(numba_cache, "choose_cache_dir", lambda: forced)
    monkeypatch.setattr(numba_cache, "_configured", False)
    numba_cache.configure()
    assert str(forced) == numba.config.CACHE_DIR


def test_user_setting_wins(monkeypatch) -> None:
    monkeypatch.setattr(numba.config, "CACHE_DIR", "/somewhere/else")
    assert numba_cache.choose_cache_dir(lambda p: False) is None


@pytest.mark.parametrize("path", ["file-not-dir"])
def test_writable_is_false_for_a_file(tmp_path: Path, path: str) -> None:
    target = tmp_path / path
    target.write_text("x")
    assert not numba_cache._writable(target)
    assert numba_cache._writable(tmp_path / "new" / "dir")


def test_every_module_with_cached_kernels_configures_the_cache_first() -> None:
    """A module defining ``cache=True`` kernels calls :func:`numba_cache.configure` before the
    first one (else a read-only install cannot even import it)."""
    missing = []
    for path in sorted(numba_cache.PACKAGE_DIR.rglob("*.py")):
        text = path.read_text()
        first = text.find("(cache=True")  # njit(cache=True ...), not prose
        if first < 0 or path.name == "numba_cache.py":
            continue
        call = text.find("numba_cache.configure()")
        if not 0 <= call < first:
            missing.append(str(path.relative_to(numba_cache.PACKAGE_DIR)))
    assert missing == []
