"""Labelling a segment map imports the model and the sampler, not the log pipeline.

A property of the imports (checked in a fresh interpreter), not a timing: ``romap label a.map``
must not import the scan pipeline, occupancy grids, region finding, plotting, or the scipy
packages only fitting and log processing use (scipy.spatial alone is 0.7 s).
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

SRC = Path(__file__).resolve().parents[2] / "src"
#: Never imported by ``romap label MAP.map`` (prefixes of module names).
NOT_ON_THE_LABEL_PATH = (
    "romap.pipeline", "romap.grids", "romap.regions", "romap.scans", "romap.align",
    "romap.plot.hallways", "matplotlib", "scipy.spatial", "scipy.special", "scipy.sparse",
    "scipy.optimize", "scipy.ndimage", "sklearn", "tqdm",
)


def modules_after_label(map_path: Path, out: Path) -> list[str]:
    code = ("import json, sys, romap.cli\n"
            f"argv = ['label', {str(map_path)!r}, '--out', {str(out)!r}, '-q']\n"
            "assert romap.cli.main(argv) == 0\n"
            "print(json.dumps(sorted(sys.modules)))")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          env={"PYTHONPATH": str(SRC)}, check=True)
    return json.loads(done.stdout.strip().splitlines()[-1])


def test_label_of_a_paper_map_imports_no_pipeline(segments_dir: Path, tmp_path: Path) -> None:
    out = tmp_path / "l.json"
    modules = modules_after_label(segments_dir / "l.map", out)
    assert out.is_file()
    assert "romap.inference.kernel" in modules  # it did label, with the numba kernel
    found = [m for m in modules if m.startswith(NOT_ON_THE_LABEL_PATH)]
    assert found == []
