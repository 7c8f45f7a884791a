"""Which labelling units make labels depend on the seed, and why (issue 11 item 5, step 1).

For every shared log (its extraction cached by ``seed_agreement.py``) and, with ``--maps``, the
paper's maps, every labelling unit is sampled as ``romap map`` samples it (the unit's labeller,
its own seed :func:`romap.labelling.hallway_seed`; the plain sampler, 4 chains x 1,000 sweeps,
unless ``--blocks``) with two base seeds (default 2 and 3: 0 and 1
are kept for the final report). Per unit that disagrees (a label or a marginal beyond 0.05) it
prints its kind, segments, Wall-object groups, both seeds' largest split R-hat, and a verdict:

* ``modes``: the R-hat of either seed is above the threshold (chains sit in different modes);
  the energy gap ``E(seed B's labels) - E(seed A's labels)`` of the two final labellings
  (``KernelEnergy``) says how close the competing modes are;
* ``MC``: both seeds' chains agree in distribution (R-hat fine); the difference is Monte Carlo
  error of too few draws.

For units of at most ``--exact`` segments it also prints the largest error of each seed's
marginals against exact enumeration (``inference/kernel_enumerate.py``). The marginals compared
are the sampler's (before the room rules of ``labelling.label_hallways``). No labels are used.

Run: ``PYTHONPATH=src python benchmarks/seed_diagnosis.py --maps``
"""

from __future__ import annotations

import argparse
import os
import pickle
import warnings
from pathlib import Path

for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import numpy as np  # noqa: E402

SHARED = Path(__file__).resolve().parents[1] / ".." / "shared" / "data"
LOGS = SHARED / "radish-logs" / "corrected"
MAPS = SHARED / "radish-segments"
TOLERANCE = 0.05


def units_of(seg_map, labeler):
    """(name, kind, view, labeller) of every labelling unit, as ``label_hallways`` forms them."""
    from romap.labelling import _units, resolve_room_labeler  # noqa: PLC0415

    by_region = seg_map.regions is not None and bool(seg_map.region_table)
    room = resolve_room_labeler(None, labeler) if by_region else labeler
    room.block_every, room.block_moves = labeler.block_every, labeler.block_moves
    for unit, (_, view) in _units(seg_map).items():
        kind = seg_map.region_table[unit].kind if by_region else "hallway"
        yield unit, kind, view, (labeler if kind == "hallway" else room)


def sample(labeler, unit: int, view, seed: int):
    from romap.labelling import hallway_seed  # noqa: PLC0415

    labeler.seed = hallway_seed(seed, unit)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return labeler.sample(view)


def exact_error(labeler, view, result) -> float:
    from romap.inference.exact_units import marginals_from_energies  # noqa: PLC0415
    from romap.inference.kernel_enumerate import kernel_energies  # noqa: PLC0415
    from romap.model.instance import build_instances  # noqa: PLC0415

    worst = 0.0
    for inst in build_instances(view):
        marg, _ = marginals_from_energies(kernel_energies(labeler.model_, inst), inst.n)
        worst = max(worst, float(np.abs(marg - result.marginals[inst.index]).max()))
    return worst


def mode_gap(labeler, view, *results) -> float:
    """Energy gap (nats) between the best and the worst distinct final chain states of the
    results (both seeds): how far apart the modes the chains end in are (0: one state)."""
    from romap.inference.kernel_energy import KernelEnergy  # noqa: PLC0415
    from romap.model.instance import build_instances  # noqa: PLC0415

    gap = 0.0
    for inst in build_instances(view):
        energy = KernelEnergy(labeler.model_, inst)
        finals = {tuple(r.final_labels[c, inst.index]) for r in results
                  for c in range(r.final_labels.shape[0])}
        e = [energy(np.array(f, dtype=np.int64)) for f in finals]
        gap += max(e) - min(e)
    return gap


def diagnose(name: str, seg_map, labeler, seeds, exact_max: int) -> list[dict]:
    rows = []
    for unit, kind, view, lab in units_of(seg_map, labeler):
        a, b = (sample(lab, unit, view, s) for s in seeds)
        dm = float(np.abs(a.marginals - b.marginals).max())
        agree = int(np.sum(a.labels == b.labels))
        if dm <= TOLERANCE and agree == len(view):
            continue
        rhat = (float(np.max(a.rhat)), float(np.max(b.rhat)))
        gap = mode_gap(lab, view, a, b)
        groups = int(len(np.unique(view.wall_groups[view.wall_groups >= 0]))
                     if view.wall_groups is not None else len(np.unique(view.sides)))
        row = {"where": name, "unit": unit, "kind": kind, "n": len(view), "groups": groups,
               "disagree": len(view) - agree, "dm": dm, "rhat": rhat, "gap": gap,
               "verdict": "modes" if max(rhat) > 1.05 else "MC", "exact": None}
        if len(view) <= exact_max:
            row["exact"] = (exact_error(lab, view, a), exact_error(lab, view, b))
        rows.append(row)
        print(f"{name:14} {kind:7} {unit:4d} n={row['n']:3d} groups={groups:2d} "
              f"disagree={row['disagree']:2d} max|dm|={dm:.3f} R-hat {rhat[0]:.3g}/{rhat[1]:.3g}"
              f" chain-state gap {gap:.2f} nats -> {row['verdict']}"
              + (f"  exact err {row['exact'][0]:.3f}/{row['exact'][1]:.3f}"
                 if row["exact"] else ""), flush=True)
    return rows


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--logs", type=Path, default=LOGS)
    ap.add_argument("--cache", type=Path, default=Path("/tmp/romap-seeds-v2"))
    ap.add_argument("--maps", type=Path, default=None, nargs="?", const=MAPS)
    ap.add_argument("--seeds", type=int, nargs=2, default=(2, 3))
    ap.add_argument("--exact", type=int, default=10, help="enumerate units up to this size")
    ap.add_argument("--only", nargs="*", default=None, help="log or map names to run")
    ap.add_argument("--blocks", type=int, default=0, help="sweeps between block passes (0)")
    ap.add_argument("--block-moves", default="all", choices=("all", "cluster"))
    args = ap.parse_args()
    from romap.io.paper_format import read_paper_map  # noqa: PLC0415
    from romap.labelling import resolve_labeler  # noqa: PLC0415

    labeler = resolve_labeler(None)
    # the plain sampler (4 x 1,000) unless --blocks: the shipped models' exact units and
    # convergence rule are not used here (``Labeler.sample`` is the fixed-sweep sampler)
    labeler.block_every, labeler.block_moves = args.blocks, args.block_moves
    items = [(p.name.split(".")[0], lambda p=p: pickle.loads(p.read_bytes()))
             for p in sorted(args.cache.glob("*.pkl"))]
    if args.maps is not None:
        items += [(f"map {p.stem}", lambda p=p: read_paper_map(p))
                  for p in sorted(args.maps.glob("*.map"))]
    rows = []
    for name, load in items:
        if args.only and name not in args.only:
            continue
        rows += diagnose(name, load(), labeler, args.seeds, args.exact)
    modes = [r for r in rows if r["verdict"] == "modes"]
    print(f"\n{len(rows)} units disagree: {len(modes)} modes (R-hat > 1.05), "
          f"{len(rows) - len(modes)} Monte Carlo; sizes {sorted(r['n'] for r in rows)}")


if __name__ == "__main__":
    main()
