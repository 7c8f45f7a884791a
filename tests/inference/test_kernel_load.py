"""Loading a cached numba function without numba's registry refresh (the warm start)."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import textwrap
from pathlib import Path

from romap.inference.kernel_load import load_cached

_MODULE = '''
import numpy as np
from numba import njit


@njit(cache=True)
def weighted(x, w):
    out = np.zeros(x.shape[0])
    for i in range(x.shape[0]):
        out[i] = x[i] * w + 1.0
    return out
'''

_CHILD = '''
import json, sys
import numpy as np
import cachedmod
from romap.inference.kernel_load import load_cached
x = np.arange(5.0)
loaded = load_cached(cachedmod.weighted, (x, 2.0)) if sys.argv[1] == "fast" else None
print(json.dumps({"loaded": loaded, "result": cachedmod.weighted(x, 2.0).tolist(),
                  "refreshed": "numba.np.arraymath" in sys.modules,
                  "signatures": len(cachedmod.weighted.signatures)}))
'''


def _run(tmp: Path, mode: str) -> dict:
    env = dict(os.environ, NUMBA_CACHE_DIR=str(tmp / "cache"),
               PYTHONPATH=os.pathsep.join([str(tmp), *sys.path]))
    run = subprocess.run([sys.executable, "-c", _CHILD, mode], env=env, capture_output=True,
                         text=True, check=True, cwd=tmp)
    return json.loads(run.stdout.strip().splitlines()[-1])


def test_loads_what_an_earlier_process_compiled_without_refreshing(tmp_path) -> None:
    (tmp_path / "cachedmod.py").write_text(textwrap.dedent(_MODULE))
    expected = [1.0, 3.0, 5.0, 7.0, 9.0]
    cold = _run(tmp_path, "fast")  # empty cache: a miss, then numba compiles on the call
    assert cold["loaded"] is False
    assert cold["result"] == expected
    warm = _run(tmp_path, "fast")
    assert warm == {"loaded": True, "result": expected, "refreshed": False, "signatures": 1}
    ordinary = _run(tmp_path, "ordinary")  # numba's own load refreshes the registries
    assert ordinary["result"] == expected
    assert ordinary["refreshed"] is True


def test_anything_unexpected_means_the_ordinary_path() -> None:
    class NotADispatcher:
        pass

    assert load_cached(NotADispatcher(), (1.0,)) is False
