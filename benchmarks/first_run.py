"""The first ``romap label`` after installing, from a fresh virtual environment (issue 13 item 5).

Run from the repository root: ``python benchmarks/first_run.py``. Creates a virtual environment
in a temporary folder whose dependencies come from the running interpreter's environment (a
``.pth`` file: nothing is downloaded), installs this checkout's ``src/romap`` into it by copying
it without any ``__pycache__`` (what ``pip install`` puts there; copied because no wheel
builder is available offline), so numba's cache is empty, points ``HOME`` and
``XDG_CACHE_HOME`` at the temporary folder, and times ``romap label l.map --out l.json`` twice:
the first run compiles the kernels (target <= 10 s), the second loads them (warm, <= 2 s).
Prints wall and CPU seconds of each (the machine may be shared) and, as its last line, one
JSON object.
"""

from __future__ import annotations

import json
import os
import resource
import shutil
import site
import subprocess
import sys
import tempfile
import time
import venv
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
L_MAP = ROOT.parent / "shared" / "data" / "radish-segments" / "l.map"


def fresh_env(where: Path) -> Path:
    """A virtual environment with this checkout installed; returns its python."""
    venv.create(where, with_pip=False)
    python = where / "bin" / "python"
    purelib = Path(subprocess.run([python, "-c", "import sysconfig; print(sysconfig.get_path("
                                   "'purelib'))"], capture_output=True, text=True,
                                  check=True).stdout.strip())
    (purelib / "romap_bench_deps.pth").write_text("\n".join(site.getsitepackages()) + "\n")
    shutil.copytree(ROOT / "src" / "romap", purelib / "romap",
                    ignore=shutil.ignore_patterns("__pycache__"))
    return python


def timed_label(python: Path, out: Path, env: dict) -> tuple[float, float]:
    """Wall and CPU seconds (the child's user + system time) of one ``romap label``."""
    c0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    run = subprocess.run([python, "-m", "romap", "label", str(L_MAP), "--out", str(out)],
                         env=env, capture_output=True, text=True, check=False, cwd=out.parent)
    seconds = time.perf_counter() - t0
    c1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    if run.returncode != 0:
        raise SystemExit(f"romap label failed: {run.stderr.strip()}")
    print(run.stderr.strip() or "(nothing on stderr)")
    return seconds, (c1.ru_utime - c0.ru_utime) + (c1.ru_stime - c0.ru_stime)


def main() -> None:
    if not L_MAP.is_file():
        raise SystemExit(f"{L_MAP} is missing")
    with tempfile.TemporaryDirectory(prefix="romap-first-run-") as tmp:
        tmp_path = Path(tmp)
        t0 = time.perf_counter()
        python = fresh_env(tmp_path / "venv")
        install = time.perf_counter() - t0
        env = {k: v for k, v in os.environ.items() if not k.startswith(("NUMBA_", "PYTHON"))}
        env.update(HOME=str(tmp_path), XDG_CACHE_HOME=str(tmp_path / "cache"),
                   ROMAP_COMPILE_NOTICE="1")
        first = timed_label(python, tmp_path / "l.json", env)
        warm = timed_label(python, tmp_path / "l2.json", env)
    load = os.getloadavg()[0]
    print(f"install into a fresh venv {install:.1f} s (not part of the target)")
    print(f"first romap label l.map   {first[0]:.1f} s wall, {first[1]:.1f} s CPU (target <= 10 s)")
    print(f"second romap label l.map  {warm[0]:.1f} s wall, {warm[1]:.1f} s CPU (target <= 2 s)")
    print(f"load average (1 min) {load:.2f} on {os.cpu_count()} cores")
    print(json.dumps({"first_label_s": round(first[0], 2), "first_label_cpu_s": round(first[1], 2),
                      "warm_label_s": round(warm[0], 2), "warm_label_cpu_s": round(warm[1], 2),
                      "install_s": round(install, 1), "load_avg_1min": round(load, 2),
                      "python": sys.version.split()[0]}, separators=(",", ":")))


if __name__ == "__main__":
    main()
