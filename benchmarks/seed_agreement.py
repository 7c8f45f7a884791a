"""Do labels depend on the seed? ``romap map LOG --seed 0`` against ``--seed 1`` on real logs.

For every log the segment map is extracted once (cached as a pickle in ``--cache``: extraction
does not depend on the seed) and its hallways are labelled as ``romap map`` labels them
(:func:`romap.pipeline.label_hallways`, the default model unless ``--model``) with seeds 0 and 1
(``--seeds A B`` for others). Per log it prints the labelled segments, the share whose labels
agree, the largest and the number of marginal differences above 0.05, and how many hallways
failed the R-hat check (first seed). ``--maps DIR`` adds the paper's labelled ``.map`` files
(their hallways; no labels are used). ``--before-src PATH`` first runs the same comparison in a
subprocess on another source tree (e.g. ``/work/main/src``, the sampler before this change), so
before and after come from the same run; ``--same-settings`` gives that run this command's
sampler flags (to time a driver change under the same sampler). Times are CPU seconds per
labelling of the whole log (the machine may be shared), after one untimed warm-up labelling
(numba compilation). The sampler flags apply to the hallway labeller and to the shipped room
model alike. ``--compare DIR0 DIR1`` compares two ``romap map`` output folders.

Run: ``PYTHONPATH=src python benchmarks/seed_agreement.py --before-src ../main/src``
"""

from __future__ import annotations

import argparse
import json
import os
import pickle
import subprocess
import sys
import time
import warnings
from pathlib import Path

for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import numpy as np  # noqa: E402

SHARED = Path(__file__).resolve().parents[1] / ".." / "shared" / "data"
LOGS = SHARED / "radish-logs" / "corrected"
MAPS = SHARED / "radish-segments"
TOLERANCE = 0.05


def agreement(a_labels: np.ndarray, a_marg: np.ndarray, b_labels: np.ndarray,
              b_marg: np.ndarray) -> dict:
    """Label agreement and marginal differences over the segments labelled in both."""
    ok = (a_labels >= 0) & (b_labels >= 0)
    diff = np.abs(a_marg[ok] - b_marg[ok]).max(axis=1) if ok.any() else np.zeros(0)
    return {"segments": int(ok.sum()),
            "agree": float(np.mean(a_labels[ok] == b_labels[ok])) if ok.any() else 1.0,
            "max_marginal_diff": float(diff.max()) if len(diff) else 0.0,
            "over_tolerance": int(np.sum(diff > TOLERANCE))}


def extracted(log: Path, cache: Path):
    """The log's segment map (hallways found), cached."""
    from romap.pipeline import extract_map  # noqa: PLC0415

    path = cache / (log.name.split(".")[0] + ".pkl")
    if path.is_file():
        return pickle.loads(path.read_bytes())
    seg_map = extract_map(log)
    cache.mkdir(parents=True, exist_ok=True)
    path.write_bytes(pickle.dumps(seg_map))
    return seg_map


def labeler_for(args: argparse.Namespace):
    """The model with the requested sampler settings (only those given are changed)."""
    from romap.pipeline import resolve_labeler  # noqa: PLC0415

    return with_settings(resolve_labeler(args.model), args)


def with_settings(labeler, args: argparse.Namespace):
    """``labeler`` with the sampler flags given on the command line."""
    for flag, _ in SAMPLER_FLAGS:
        value = getattr(args, flag_dest(flag))
        if value is not None:
            setattr(labeler, flag_dest(flag), value)
    return labeler


def room_labeler_for(args: argparse.Namespace, labeler):
    """The shipped room model with the same sampler flags (None: nothing given)."""
    from romap.labelling import resolve_room_labeler  # noqa: PLC0415

    if not sampler_flags(args):
        return None
    return with_settings(resolve_room_labeler(None, labeler), args)


def label_twice(seg_map, args: argparse.Namespace) -> dict:
    """Label with the two seeds; agreement, CPU seconds per labelling, unconverged hallways."""
    from romap.pipeline import label_hallways  # noqa: PLC0415

    out, failed, seconds = [], 0, 0.0
    for seed in args.seeds:
        labeler = labeler_for(args)
        labeler.seed = seed
        t0 = time.process_time()
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            labelled = label_hallways(seg_map, labeler,
                                      room_model=room_labeler_for(args, labeler))
        seconds += time.process_time() - t0
        if seed == args.seeds[0]:
            failed = sum("R-hat" in str(w.message) and "disagree in" not in str(w.message)
                         for w in caught)
        out.append(labelled)
    a, b = out
    if len(a) == 0 or a.marginals is None:
        row = agreement(a.labels, np.zeros((len(a), 3)), b.labels, np.zeros((len(b), 3)))
    else:
        row = agreement(a.labels, a.marginals, b.labels, b.marginals)
    row.update(hallways=len(seg_map.hallway_ids), unconverged=failed, seconds=seconds / 2)
    return row


def warm_up(args: argparse.Namespace) -> None:
    """Label a small synthetic hallway once, so numba compilation is not timed."""
    from romap.segment_map import SegmentMap  # noqa: PLC0415

    starts = [[0, 1], [2.2, 1], [3.2, 1.1], [0, -1], [2.5, -1]]
    ends = [[2, 1], [3.1, 1], [5, 1], [2.4, -1], [5, -1]]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        labeler_for(args).predict(SegmentMap.from_arrays(starts, ends, sides=[1, 1, 1, -1, -1]))


def run_logs(args: argparse.Namespace) -> dict:
    from romap.io.paper_format import read_paper_map  # noqa: PLC0415

    warm_up(args)
    rows = {}
    for log in sorted(Path(args.logs).glob("*.log*")):
        rows[log.name.split(".")[0]] = label_twice(extracted(log, args.cache), args)
    if args.maps is not None:
        for path in sorted(Path(args.maps).glob("*.map")):
            rows[f"map {path.stem}"] = label_twice(read_paper_map(path), args)
    return rows


def print_table(title: str, rows: dict) -> None:
    print(f"\n{title}")
    print(f"{'log':18} {'hallways':>8} {'segments':>8} {'agree':>7} {'max|dm|':>8} "
          f"{'>0.05':>6} {'R-hat fail':>10} {'CPU s':>8}")
    for name, r in rows.items():
        print(f"{name:18} {r['hallways']:8d} {r['segments']:8d} {100 * r['agree']:6.1f}% "
              f"{r['max_marginal_diff']:8.3f} {r['over_tolerance']:6d} "
              f"{r.get('unconverged', 0):10d} {r['seconds']:8.2f}")


def compare_dirs(dir0: Path, dir1: Path) -> dict:
    """Agreement of the map.json files of two ``romap map`` output folders."""
    from romap.io.formats import read_map  # noqa: PLC0415

    a, b = read_map(dir0 / "map.json"), read_map(dir1 / "map.json")
    if a.marginals is None or b.marginals is None:
        return agreement(a.labels, np.zeros((len(a), 3)), b.labels, np.zeros((len(b), 3)))
    return agreement(a.labels, a.marginals, b.labels, b.marginals)


#: Sampler flags of this script and their types (``--blocks`` is ``block_every``).
SAMPLER_FLAGS = (("chains", int), ("sweeps", int), ("burn-in", int), ("anneal", int),
                 ("temps", int), ("min-beta", float), ("start", str), ("blocks", int),
                 ("decision", str), ("exact-states", int), ("max-mcse", float),
                 ("max-sweeps", int), ("block-moves", str))


def flag_dest(flag: str) -> str:
    """The Labeler attribute a sampler flag sets."""
    return {"chains": "n_chains", "sweeps": "n_sweeps", "temps": "n_temps",
            "blocks": "block_every"}.get(flag, flag.replace("-", "_"))


def sampler_flags(args: argparse.Namespace) -> list[str]:
    """The sampler flags given on this command line, to repeat them in the before run."""
    out = []
    for flag, _ in SAMPLER_FLAGS:
        value = getattr(args, flag_dest(flag))
        if value is not None:
            out += [f"--{flag}", str(value)]
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--logs", type=Path, default=LOGS)
    ap.add_argument("--cache", type=Path, default=Path("/tmp/romap-seeds-v2"),
                    help="extracted maps (with regions); delete it when extraction changes")
    ap.add_argument("--maps", type=Path, default=None, nargs="?", const=MAPS,
                    help=f"also the labelled .map files of this folder (default {MAPS})")
    ap.add_argument("--model", default=None)
    ap.add_argument("--before-src", type=Path, default=None,
                    help="also run on this source tree (its defaults) in a subprocess first")
    ap.add_argument("--same-settings", action="store_true",
                    help="give the --before-src run this run's sampler flags (default: its own)")
    ap.add_argument("--json", action="store_true", help="print one JSON object only")
    ap.add_argument("--seeds", type=int, nargs=2, default=(0, 1),
                    help="the two seeds compared (default 0 1)")
    ap.add_argument("--compare", nargs=2, type=Path, metavar="DIR")
    for flag, kind in SAMPLER_FLAGS:
        ap.add_argument(f"--{flag}", dest=flag_dest(flag), type=kind, default=None)
    args = ap.parse_args()
    if args.compare:
        print(json.dumps(compare_dirs(*args.compare)))
        return
    if args.before_src is not None:
        env = dict(os.environ, PYTHONPATH=str(args.before_src.resolve()))
        cmd = [sys.executable, __file__, "--json", "--logs", str(args.logs), "--cache",
               str(args.cache), "--seeds", *map(str, args.seeds)]
        cmd += ["--model", args.model] if args.model else []
        cmd += ["--maps", str(args.maps)] if args.maps is not None else []
        if args.same_settings:
            cmd += sampler_flags(args)
        before = json.loads(subprocess.run(cmd, env=env, check=True, capture_output=True,
                                           text=True).stdout.strip().splitlines()[-1])
        which = "the same settings" if args.same_settings else "its default sampler"
        print_table(f"before ({args.before_src}, {which})", before)
    rows = run_logs(args)
    if args.json:
        print(json.dumps(rows))
        return
    settings = {flag_dest(f): getattr(args, flag_dest(f)) for f, _ in SAMPLER_FLAGS
                if getattr(args, flag_dest(f)) is not None}
    print_table(f"after (this tree, settings {settings or 'of the model'})", rows)


if __name__ == "__main__":
    main()
