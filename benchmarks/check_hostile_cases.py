"""Try every case of issue 15 (sections 1-4 and 6) through the CLI and say whether it holds.

Usage: ``PYTHONPATH=src python benchmarks/check_hostile_cases.py [--only WORD]``.

A case runs ``python -m romap ...`` on an input built from the issue's text and checks what a
user sees: an error is one line naming the file, exit status 1, no traceback; what should work
works; what romap writes, romap reads; a failed run leaves the previous output whole. Each row
prints OK or FAIL, the exit status and the first line of stderr. ``docs/robustness.md`` lists
the result of each case.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
SHARED = REPO.parent / "shared" / "data"
A_MAP = SHARED / "radish-segments" / "a.map"
MODEL = REPO / "src" / "romap" / "data" / "default_model.json"


@dataclass
class Run:
    """What one CLI call did."""

    status: int
    err: str
    seconds: float

    @property
    def first(self) -> str:
        lines = [ln for ln in self.err.splitlines() if ln.strip()]
        return lines[0] if lines else ""

    def one_line_error(self, name: str) -> bool:
        """Exit 1, no traceback, an error line that names ``name`` (a file or flag)."""
        errors = [ln for ln in self.err.splitlines() if ": error:" in ln]
        return (self.status == 1 and "Traceback" not in self.err and len(errors) == 1
                and name in errors[0])


def romap(*args: object, cwd: Path | None = None) -> Run:
    env = {**os.environ, "PYTHONPATH": str(REPO / "src")}
    start = time.perf_counter()
    done = subprocess.run([sys.executable, "-m", "romap", *map(str, args)], capture_output=True,
                          text=True, env=env, cwd=cwd, timeout=300, check=False)
    return Run(done.returncode, done.stderr, time.perf_counter() - start)


def _model(tmp: Path, name: str, edit: Callable[[dict], None] | None = None,
           text: str | None = None) -> Path:
    path = tmp / name
    if text is None:
        doc = json.loads(MODEL.read_text())
        edit(doc)  # type: ignore[misc]
        text = json.dumps(doc)
    path.write_text(text)
    return path


def _template(doc: dict, name: str) -> dict:
    return next(t for t in doc["model"]["templates"] if t["name"] == name)


def _flaser(ranges: list[float], t: float, pose: tuple[float, float] = (1.0, 2.0)) -> str:
    body = " ".join(f"{r:.3f}" for r in ranges)
    x, y = pose
    return f"FLASER {len(ranges)} {body} {x} {y} 0.5 {x} {y} 0.5 {t} h {t}\n"


def cases(tmp: Path) -> dict[str, Callable[[], tuple[bool, Run]]]:
    """Case name -> a function that runs it and says whether it holds."""
    out: dict[str, Callable[[], tuple[bool, Run]]] = {}

    def error_case(key: str, name: str, *args: object) -> None:
        def run() -> tuple[bool, Run]:
            result = romap(*args)
            return result.one_line_error(name), result
        out[key] = run

    # --- 1. tracebacks -----------------------------------------------------------------------
    huge = tmp / "huge-hallway.map"
    huge.write_text(f"L{'9' * 5000}_0:  (0,0) -- (1,0) W\n")
    error_case("1 .map hallway number of 5,000 digits", "huge-hallway.map", "stats", huge)
    error_case("1 model format_version of 5,000 digits", "v999.json", "label", A_MAP, "--out",
               tmp / "o.json", "--model",
               _model(tmp, "v999.json", text=MODEL.read_text().replace(
                   '"format_version": 1', '"format_version": ' + "9" * 5000, 1)))
    error_case("1 model JSON nested 6,000 deep", "deep.json", "label", A_MAP, "--out",
               tmp / "o.json", "--model", _model(tmp, "deep.json", text='{"format": "romap-model",'
                                                 ' "params": ' + "[" * 6000 + "]" * 6000 + "}"))
    for value in (0.0, -1.0):
        error_case(f"1 model wall_alignment std {value}", "std", "label", A_MAP, "--out",
                   tmp / "o.json", "--model", _model(
                       tmp, f"std{value}.json",
                       lambda d, v=value: _template(d, "wall_alignment")["params"].update(std=v)))
    error_case("1 model format_version true", "format_version", "label", A_MAP, "--out",
               tmp / "o.json", "--model",
               _model(tmp, "vtrue.json", lambda d: d.update(format_version=True)))
    error_case("1 model unknown params key", "unknown key 'nope'", "label", A_MAP, "--out",
               tmp / "o.json", "--model",
               _model(tmp, "unknown.json", lambda d: d["params"].update(nope=1)))
    for value in (-1.0, float("inf")):
        error_case(f"1 model sigma {value}", "sigma", "label", A_MAP, "--out", tmp / "o.json",
                   "--model", _model(tmp, f"sigma{value}.json",
                                     lambda d, v=value: d["params"].update(sigma=v)))
    error_case("1 model absurd weight 1e300", "weights", "label", A_MAP, "--out",
               tmp / "o.json", "--model",
               _model(tmp, "w.json", lambda d: d["model"]["weights"].__setitem__(0, 1e300)))
    for verb in ("label", "map", "simulate", "demo", "train"):
        args = {"label": [A_MAP, "--out", tmp / "o.json"],
                "map": [SHARED / "radish-logs/corrected/csail-corrected.log.gz", "--out",
                        tmp / "m"],
                "simulate": ["--out", tmp / "s"], "demo": [],
                "train": [A_MAP, "--out", tmp / "t.json", "--method", "mcmc"]}[verb]

        def seed(verb: str = verb, args: list = args) -> tuple[bool, Run]:
            result = romap(verb, *args, "--seed", "-1")
            return (result.status == 2 and "Traceback" not in result.err
                    and "--seed" in result.err), result
        out[f"1 --seed -1 on {verb} (usage error, exit 2)"] = seed
    source = tmp / "surrogate.json"
    labelled = json.loads(romap_json(tmp, A_MAP))
    labelled["source"] = "\ud800"
    source.write_text(json.dumps(labelled))
    error_case("1 JSON map source with a lone surrogate, label --plot", "surrogate.json",
               "label", source, "--out", tmp / "sur-out.json", "--plot", tmp / "sur.png")
    world = tmp / "empty-world.json"

    def empty_world() -> tuple[bool, Run]:
        made = romap("simulate", "--out", tmp / "w0", "-q")
        doc = json.loads((tmp / "w0" / "world.json").read_text())
        doc.update(walls=[], doors=[], clutter=[])
        world.write_text(json.dumps(doc))
        result = romap("simulate", "--world", world, "--out", tmp / "w1", "-q")
        ok = made.status == 0 and (result.status == 0 or result.one_line_error("empty-world"))
        ok = ok and (result.status == 0 or not (tmp / "w1").exists())
        return ok, result
    out["1 world with empty walls, doors, clutter (simulate --world)"] = empty_world

    # --- 2. hangs and memory -----------------------------------------------------------------
    digits = tmp / "digits.map"
    digits.write_text("L1_0:  (" + "1" * 50_000 + "\n")

    def linear() -> tuple[bool, Run]:
        result = romap("stats", digits)
        return result.one_line_error("digits.map") and result.seconds < 30, result
    out["2 .map line L1_0: ( + 50,000 digits (no backtracking)"] = linear
    error_case("2 --chains 1000000", "chains", "label", A_MAP, "--out", tmp / "o.json",
               "--chains", 1_000_000)
    error_case("2 --sweeps 100000000", "sweeps", "label", A_MAP, "--out", tmp / "o.json",
               "--sweeps", 100_000_000)
    error_case("2 model file n_chains 1000000", "params.n_chains", "label", A_MAP, "--out",
               tmp / "o.json", "--model",
               _model(tmp, "chains.json", lambda d: d["params"].update(n_chains=1_000_000)))
    far = tmp / "far.log"
    far.write_text("".join(_flaser([1.0, 2.0, 3.0], float(k), (1e9 if k == 3 else 1.0, 2.0))
                           for k in range(6)))
    error_case("2 a pose at 1e9 m", "far.log", "extract", far, "--out", tmp / "far.json")
    wide = tmp / "wide.log"
    wide.write_text("".join(_flaser([1.0], float(k)) for k in range(20_000))
                    + _flaser([2.0 + (b % 100) / 100 for b in range(100_000)], 20_000.0))

    def one_wide() -> tuple[bool, Run]:
        result = romap("extract", wide, "--out", tmp / "wide.json")
        return result.status == 0 and (tmp / "wide.json").is_file(), result
    out["2 FLASER 100000 among 20,000 one-beam lines (read, ragged)"] = one_wide

    # --- 3. whatever romap writes, romap reads ------------------------------------------------
    blind = tmp / "blind.log"
    blind.write_text(_flaser([81.91] * 181, 1.0))

    def empty_map() -> tuple[bool, Run]:
        made = romap("extract", blind, "--out", tmp / "blind.json")
        result = romap("stats", tmp / "blind.json")
        return made.status == 0 and result.status == 0, result
    out["3 extract of one scan without returns, then stats"] = empty_map
    far_range = tmp / "far-range.log"
    far_range.write_text("".join(_flaser([1e30] * 90 + [2.0] * 91, float(k)) for k in range(3)))

    def far_returns() -> tuple[bool, Run]:
        made = romap("extract", far_range, "--out", tmp / "far-range.json")
        result = romap("stats", tmp / "far-range.json")
        return made.status == 0 and result.status == 0, result
    out["3 ranges of 1e30 m: extract, then stats reads it"] = far_returns
    for char, label in (("\x00", "NUL"), ("\x1b", "ESC")):
        bad = tmp / f"id-{label}.map"
        bad.write_text(f"L1_{char}0:  (0,0) -- (1,0) W\n")
        error_case(f"3 .map id with {label}", f"id-{label}.map", "stats", bad)

    def world_round_trip() -> tuple[bool, Run]:
        made = romap("simulate", "--style", "building", "--out", tmp / "wb", "-q")
        result = romap("simulate", "--world", tmp / "wb" / "world.json", "--out", tmp / "wb2",
                       "-q")
        return made.status == 0 and result.status == 0, result
    out["3 simulate's world.json read back by simulate --world"] = world_round_trip

    # --- 4. several files are one output -------------------------------------------------------
    def picture_fails() -> tuple[bool, Run]:
        target = tmp / "keep.json"
        target.write_text("old")
        (tmp / "pic.png").mkdir(exist_ok=True)  # a folder where the picture should go
        result = romap("label", A_MAP, "--out", target, "--plot", tmp / "pic.png")
        return result.status == 1 and target.read_text() == "old", result
    out["4 label --plot whose picture cannot be written leaves the old map"] = picture_fails

    def stale_tmp() -> tuple[bool, Run]:
        stale = tmp / ".fresh.json.romap-999999999-1.tmp"
        stale.write_text("half")
        result = romap("label", A_MAP, "--out", tmp / "fresh.json", "-q")
        return result.status == 0 and not stale.exists(), result
    out["4 a killed run's hidden .tmp file is removed by the next run"] = stale_tmp

    def two_runs_one_folder() -> tuple[bool, Run]:
        env = {**os.environ, "PYTHONPATH": str(REPO / "src")}
        log = SHARED / "radish-logs/corrected/freiburg-101-corrected.log.gz"
        first = subprocess.Popen([sys.executable, "-m", "romap", "map", str(log), "--out",
                                  str(tmp / "two"), "-q", "--pictures", "none"], env=env,
                                 stderr=subprocess.DEVNULL)
        deadline = time.monotonic() + 120
        while not (tmp / "two" / ".romap-lock").exists() and time.monotonic() < deadline:
            time.sleep(0.2)
        second = romap("map", log, "--out", tmp / "two", "-q", "--pictures", "none")
        first.kill()  # kill -9 mid-run: the folder must hold no half-written set
        first.wait()
        visible = sorted(p.name for p in (tmp / "two").iterdir() if not p.name.startswith("."))
        third = romap("map", log, "--out", tmp / "two", "-q", "--pictures", "none")
        after = sorted(p.name for p in (tmp / "two").iterdir() if not p.name.startswith("."))
        ok = (second.one_line_error("another romap run") and visible in ([], ["map.json"])
              and third.status == 0 and after == ["map.json"])
        return ok, second
    out["4 two map runs on one folder: the second refused; kill -9 leaves no mix"] = \
        two_runs_one_folder

    # --- 6. smaller --------------------------------------------------------------------------
    error_case("6 model n_chains 0 names the file", "zero-chains.json", "label", A_MAP, "--out",
               tmp / "o.json", "--model",
               _model(tmp, "zero-chains.json", lambda d: d["params"].update(n_chains=0)))

    def no_trajectory() -> tuple[bool, Run]:
        doc = json.loads((tmp / "w0" / "world.json").read_text())
        doc.pop("trajectory", None)
        path = tmp / "no-trajectory.json"
        path.write_text(json.dumps(doc))
        result = romap("simulate", "--world", path, "--out", tmp / "w2", "-q")
        return result.one_line_error("no-trajectory.json"), result
    out["6 a world without trajectory names the file"] = no_trajectory
    newline = tmp / "a\nb.map"
    newline.write_text("nonsense\n")
    error_case("6 a newline in a file name stays on one line", "'", "stats", newline)
    error_case("6 --max-range 0", "max", "extract", far, "--out", tmp / "x.json",
               "--max-range", 0)
    error_case("6 --laser 0", "laser", "extract", far, "--out", tmp / "x.json", "--laser", 0)
    csv = tmp / "under.csv"
    csv.write_text("id,x1,y1,x2,y2\na,1_0,0,1,1\n")
    error_case("6 CSV 1_0 is not 10.0", "under.csv", "stats", csv)

    def numpy_note() -> tuple[bool, Run]:
        path = _model(tmp, "numpy.json", lambda d: d["params"].update(backend="numpy",
                                                                       n_sweeps=50, burn_in=10))
        result = romap("label", A_MAP, "--out", tmp / "np.json", "--model", path)
        return result.status == 0 and "numpy" in result.err, result
    out["6 a model asking for the numpy backend gets a note"] = numpy_note
    return out


def romap_json(tmp: Path, paper_map: Path) -> str:
    """a.map labelled, as JSON text."""
    target = tmp / "a-labelled.json"
    if not target.exists():
        romap("label", paper_map, "--out", target, "-q")
    return target.read_text()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--only", default="", help="run the cases whose name holds this text")
    args = parser.parse_args()
    tmp = Path(tempfile.mkdtemp(prefix="romap-hostile-"))
    try:
        failed = 0
        for name, run in cases(tmp).items():
            if args.only not in name:
                continue
            ok, result = run()
            failed += not ok
            print(f"{'OK  ' if ok else 'FAIL'} {name:<66} exit {result.status}  "
                  f"{result.first[:100]!r}", flush=True)
        print(f"{failed} failing")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
