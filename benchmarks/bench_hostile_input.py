"""Readers stay linear on hostile input: time per character of pathological lines as they grow.

Usage: ``PYTHONPATH=src python benchmarks/bench_hostile_input.py [--sizes 12500 25000 50000]``.
For each size N it times (best of 3) the ``.map`` reader on ``L1_0:  (`` + N digits (the line
that took 84 s at N = 50,000 with the old regular expression), the CSV reader on a cell of N
digits and the model-file reader on JSON nested N/10 deep, and prints the seconds and the ratio
to the smallest size: linear readers give ratios close to N / N_smallest.
"""

from __future__ import annotations

import argparse
import contextlib
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

from romap.errors import InputError
from romap.io.csv_format import parse_csv_map
from romap.io.paper_format import parse_paper_map


def _best(run: Callable[[], None], repeat: int = 3) -> float:
    best = float("inf")
    for _ in range(repeat):
        start = time.perf_counter()
        with contextlib.suppress(InputError):
            run()
        best = min(best, time.perf_counter() - start)
    return best


def _model_file(depth: int, folder: Path) -> Callable[[], None]:
    from romap.labeler import Labeler  # noqa: PLC0415

    path = folder / f"deep{depth}.json"
    path.write_text('{"format": "romap-model", "params": ' + "[" * depth + "]" * depth + "}")
    return lambda: Labeler.load(path)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[12_500, 25_000, 50_000])
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        cases: dict[str, Callable[[int], Callable[[], None]]] = {
            ".map digits": lambda n: lambda: parse_paper_map("L1_0:  (" + "1" * n + "\n", "h"),
            ".map parens": lambda n: lambda: parse_paper_map("L1_0:  " + "(" * n + "\n", "h"),
            ".csv digits": lambda n: lambda: parse_csv_map(f"id,x1,y1,x2,y2\na,{'1' * n},0,1,1\n",
                                                           "h"),
            "model nesting": lambda n: _model_file(n // 10, Path(tmp)),
        }
        print(f"{'input':15} " + " ".join(f"{n:>10}" for n in args.sizes) + "   ratios")
        for name, make in cases.items():
            times = [_best(make(n)) for n in args.sizes]
            ratios = " ".join(f"{t / times[0]:.1f}" for t in times)
            print(f"{name:15} " + " ".join(f"{t:10.5f}" for t in times) + f"   {ratios}")


if __name__ == "__main__":
    main()
