"""Gibbs sampler speed: numba kernel vs numpy reference, growth with size, shared environments.

Run from the repository root: ``python benchmarks/bench_gibbs.py [--quick]``. Prints a table
per measurement and, as its last line, one JSON object with at least
``ms_per_1000_sweeps_100_segments`` and ``numpy_over_numba_ratio``. Timings are the minimum
over repeats (the machine may be shared); CPU times are printed beside wall times.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
import time
from pathlib import Path

# one core: BLAS threads left spinning after the weight fit would share the 2-core machine
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import numpy as np  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
sys.path[:0] = [str(ROOT / "src"), str(ROOT)]

import numba  # noqa: E402
from tests.model.factories import synthetic_map  # noqa: E402

from romap.hallways.frames import assign_hallway_frames  # noqa: E402
from romap.inference.kernel import KernelSweeper  # noqa: E402
from romap.inference.reference import reference_sweeps  # noqa: E402
from romap.io.paper_format import read_paper_map  # noqa: E402
from romap.labeler import Labeler  # noqa: E402
from romap.learning import fit_pseudo_likelihood  # noqa: E402
from romap.model import RomapModel, build_instances  # noqa: E402
from romap.segment_map import SegmentMap  # noqa: E402

SEGMENTS = ROOT.parent / "shared" / "data" / "radish-segments"
FREIBURG_079 = ROOT.parent / "shared" / "data" / "radish-logs" / "corrected" / (
    "freiburg-079-corrected.log.gz")


def pl_model(features: str) -> RomapModel:
    """Sub-models and pseudo-likelihood weights fitted on three synthetic 100-segment hallways
    (realistic weights; random weights would make an unrepresentative equilibrium)."""
    rng = np.random.default_rng(42)
    train = [synthetic_map(rng, 100) for _ in range(3)]
    model = RomapModel.from_feature_set(features).fit_submodels(train)
    model.weights = fit_pseudo_likelihood(model, train)
    return model


def machine() -> dict:
    """CPU model, core count, load and library versions."""
    cpu = platform.processor()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return {"cpu": cpu, "cores": os.cpu_count(), "load_avg_1min": os.getloadavg()[0],
            "python": platform.python_version(), "numpy": np.__version__,
            "numba": numba.__version__, "platform": platform.platform()}


def best(fn, repeats: int) -> tuple[float, float]:
    """Minimum wall and CPU seconds of ``fn()`` over ``repeats`` runs."""
    walls, cpus = [], []
    for _ in range(repeats):
        w0, c0 = time.perf_counter(), time.process_time()
        fn()
        walls.append(time.perf_counter() - w0)
        cpus.append(time.process_time() - c0)
    return min(walls), min(cpus)


def kernel_time(model, inst, n_sweeps: int, repeats: int,
                reuse: bool = True) -> tuple[float, float]:
    sweeper = KernelSweeper(model, inst, reuse=reuse)
    rng = np.random.default_rng(0)
    labels = rng.integers(0, 3, inst.n)
    uniforms = rng.random((n_sweeps, inst.n))
    sweeper(labels.copy(), uniforms[:1])  # compile / load cache
    return best(lambda: sweeper(labels.copy(), uniforms), repeats)


def changes_per_sweep(model, inst, n_sweeps: int) -> float:
    """Mean number of labels that change per sweep (what the kernel's memo depends on)."""
    rng = np.random.default_rng(0)
    trace, _ = KernelSweeper(model, inst)(rng.integers(0, 3, inst.n),
                                          rng.random((n_sweeps, inst.n)))
    return float((trace[1:] != trace[:-1]).sum(axis=1).mean())


def reuse_table(model, inst, repeats: int, result: dict) -> None:
    """1,000 sweeps with and without the memoised side terms, for the learned weights and for
    the same weights scaled by 0.3 (a hot chain that changes many labels per sweep)."""
    print("\nmemoised side terms, 1,000 sweeps, 100 segments, 'all' (same samples either way)")
    print("  weights        changes/sweep   reuse on   reuse off")
    for name, scale in (("learned", 1.0), ("learned x 0.3", 0.3)):
        hot = RomapModel.from_dict(model.to_dict())
        hot.weights = scale * model.weights
        on, _ = kernel_time(hot, inst, 1000, repeats, reuse=True)
        off, _ = kernel_time(hot, inst, 1000, repeats, reuse=False)
        rate = changes_per_sweep(hot, inst, 1000)
        print(f"  {name:14s} {rate:10.2f}   {on * 1e3:8.1f} ms {off * 1e3:8.1f} ms")
        key = "learned" if scale == 1.0 else "hot"
        result[f"reuse_{key}"] = {"changes_per_sweep": round(rate, 3),
                                  "ms_reuse_on": round(on * 1e3, 2),
                                  "ms_reuse_off": round(off * 1e3, 2)}


def largest_hallway(seg_map: SegmentMap):
    """The instance of the map's hallway with the most segments."""
    insts = [i for i in build_instances(seg_map) if i.hallway >= 0]
    return max(insts, key=lambda i: i.n)


def real_cases(repeats: int, result: dict) -> None:
    """What users run: the shipped default model on the largest hallway of l.map and of the
    Freiburg 079 log (extracted with the default pipeline), in ns per single-site update."""
    from romap.learning.defaults import default_model  # noqa: PLC0415
    from romap.pipeline import extract_map  # noqa: PLC0415

    model = default_model()._fitted_model()
    cases = []
    if SEGMENTS.is_dir():
        cases.append(("l.map largest hallway", largest_hallway(read_paper_map(SEGMENTS / "l.map"))))
    if FREIBURG_079.is_file():
        cases.append(("Freiburg 079 largest hallway", largest_hallway(extract_map(FREIBURG_079))))
    print("\nreal cases, shipped default model, 1,000 sweeps from random labels")
    print("  case                          segments  changes/sweep  ns/update reuse on  off")
    rows = {}
    for name, inst in cases:
        on, _ = kernel_time(model, inst, 1000, repeats, reuse=True)
        off, _ = kernel_time(model, inst, 1000, repeats, reuse=False)
        rate = changes_per_sweep(model, inst, 1000)
        per = 1e9 / (1000 * inst.n)
        print(f"  {name:29s} {inst.n:8d} {rate:14.2f} {on * per:13.0f} {off * per:8.0f}")
        rows[name] = {"segments": inst.n, "changes_per_sweep": round(rate, 2),
                      "ns_per_update_reuse_on": round(on * per, 1),
                      "ns_per_update_reuse_off": round(off * per, 1)}
    result["real_cases"] = rows


def many_hallways(rng: np.random.Generator, n_hallways: int, per: int) -> SegmentMap:
    maps = [synthetic_map(rng, per) for _ in range(n_hallways)]
    starts = np.concatenate([m.starts + np.array([0.0, 40.0 * h]) for h, m in enumerate(maps)])
    ends = np.concatenate([m.ends + np.array([0.0, 40.0 * h]) for h, m in enumerate(maps)])
    halls = np.repeat(np.arange(n_hallways), per)
    truth = np.concatenate([m.true_labels for m in maps])
    return assign_hallway_frames(SegmentMap.from_arrays(starts, ends, hallways=halls,
                                                        true_labels=truth))


def second_process_start() -> float:
    """Seconds for a fresh process to import romap and run one sweep (numba cache warm)."""
    code = ("import time; t=time.perf_counter(); import sys; sys.path[:0]=['src','.'];"
            "import numpy as np; from tests.model.factories import fitted_model, synthetic_map;"
            "from romap.inference import gibbs; m=fitted_model('all');"
            "gibbs(m, synthetic_map(np.random.default_rng(0), 20), n_chains=1, n_sweeps=1,"
            " burn_in=0); print(time.perf_counter()-t)")
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True,
                         text=True, check=True)
    return float(out.stdout.strip().splitlines()[-1])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--quick", action="store_true", help="fewer sizes and repeats")
    args = parser.parse_args()
    repeats = 3 if args.quick else 7
    info = machine()
    print("machine:", json.dumps(info))
    rng = np.random.default_rng(0)
    result: dict = {"machine": info}

    print("\n1,000 sweeps over one 100-segment hallway (numba kernel)")
    inst100 = build_instances(synthetic_map(rng, 100))[0]
    for features in ("lengths", "lengths+neighbors", "all"):
        model = pl_model(features)
        wall, cpu = kernel_time(model, inst100, 1000, repeats)
        print(f"  {features:18s} {wall * 1e3:8.1f} ms wall  {cpu * 1e3:8.1f} ms cpu")
        result[f"ms_per_1000_sweeps_100_segments_{features}"] = round(wall * 1e3, 2)
    result["ms_per_1000_sweeps_100_segments"] = result[
        "ms_per_1000_sweeps_100_segments_all"]

    model = pl_model("all")
    reuse_table(model, inst100, repeats, result)
    real_cases(repeats, result)
    n_ref = 3 if args.quick else 5
    rng_u = np.random.default_rng(1)
    labels = rng_u.integers(0, 3, inst100.n)
    uniforms = rng_u.random((n_ref, inst100.n))
    ref_wall, _ = best(lambda: reference_sweeps(model, inst100, labels.copy(), uniforms), 2)
    ker_wall, _ = kernel_time(model, inst100, 1000, repeats)
    ratio = (ref_wall / n_ref) / (ker_wall / 1000)
    print(f"\nsweeps/s, 100 segments, 'all': numba {1000 / ker_wall:,.0f}, numpy reference "
          f"{n_ref / ref_wall:,.1f}  (numpy/numba time ratio {ratio:,.0f})")
    result.update(numba_sweeps_per_s=round(1000 / ker_wall, 1),
                  numpy_sweeps_per_s=round(n_ref / ref_wall, 2),
                  numpy_over_numba_ratio=round(ratio, 1))

    print("\ngrowth, 'all' features, ms per sweep")
    print("  segments  many hallways of 100   one hallway of n")
    sizes = [50, 100, 200, 500, 1000, 2000] + ([] if args.quick else [5000, 10000])
    growth = []
    for n in sizes:
        if n >= 100:
            seg_map = many_hallways(rng, n // 100, 100)
            insts = build_instances(seg_map)
            t_many = sum(kernel_time(model, i, 20, 2)[0] for i in insts) / 20
        else:
            t_many = kernel_time(model, build_instances(synthetic_map(rng, n))[0], 20, 2)[0] / 20
        one = build_instances(synthetic_map(rng, n))[0]
        sweeps = max(2, min(20, int(2e6 / n**2)))
        t_one = kernel_time(model, one, sweeps, 2)[0] / sweeps
        mem = sum(v.nbytes for v in vars(one).values() if isinstance(v, np.ndarray))
        print(f"  {n:8d}  {t_many * 1e3:12.3f}        {t_one * 1e3:12.3f}"
              f"    instance arrays {mem / n:.0f} B/segment")
        growth.append({"segments": n, "ms_per_sweep_many_hallways": round(t_many * 1e3, 4),
                       "ms_per_sweep_one_hallway": round(t_one * 1e3, 4),
                       "instance_bytes_per_segment": round(mem / n, 1)})
    result["growth"] = growth

    if SEGMENTS.is_dir():
        print("\nwhole shared environments: fit on the other three (pseudo-likelihood), "
              "label with 4 chains x 1,000 sweeps")
        maps = {e: read_paper_map(SEGMENTS / f"{e}.map") for e in "alnu"}
        envs = {}
        for env, seg_map in maps.items():
            lab = Labeler("all").fit([m for e, m in maps.items() if e != env])
            lab.predict(seg_map)  # warm
            wall, _ = best(lambda lab=lab, seg_map=seg_map: lab.predict(seg_map), 2)
            acc = float((lab.predict(seg_map).labels == seg_map.true_labels).mean())
            print(f"  {env}.map  {len(seg_map):4d} segments  {wall:6.3f} s  accuracy {acc:.1%}")
            envs[env] = {"segments": len(seg_map), "seconds": round(wall, 3),
                         "accuracy": round(acc, 4)}
        result["environments"] = envs
        result["max_seconds_per_environment"] = max(v["seconds"] for v in envs.values())

    start = second_process_start()
    print(f"\nsecond process: import + first sweep {start:.2f} s (numba cache)")
    result["second_process_start_s"] = round(start, 2)
    print(json.dumps(result, separators=(",", ":")))


if __name__ == "__main__":
    main()
