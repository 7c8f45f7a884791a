"""``romap label MAP --model MODEL --out OUT.json``: label a map's segments with a fitted model."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from romap.commands._common import add_out, add_plot, add_scale, add_seed, add_verb
from romap.errors import InputError, RomapError
from romap.io.atomic import atomic_write_text
from romap.labeler import Labeler
from romap.labels import array_to_codes
from romap.segment_map import LEFT, NO_HALLWAY, RIGHT, SegmentMap


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = add_verb(subparsers, "label", "label the segments of a map as Wall/Door/Other",
                      "Label every segment of MAP with a fitted RO-Map model (Gibbs sampling) "
                      "and write labels and marginals as a romap JSON map.")
    parser.add_argument("map", metavar="MAP", help="segment map (.map paper format, or any "
                        "format romap.io reads)")
    parser.add_argument("--model", "-m", required=True,
                        help="fitted model file written by Labeler.save (JSON)")
    add_out(parser, "output romap JSON map with labels and marginals")
    add_plot(parser)
    add_seed(parser)
    add_scale(parser)
    parser.add_argument("--chains", type=int, default=None,
                        help="Gibbs chains per hallway; None: the model's setting")
    parser.add_argument("--sweeps", type=int, default=None,
                        help="sweeps per chain including burn-in; None: the model's")
    parser.add_argument("--burn-in", type=int, default=None,
                        help="sweeps discarded per chain; None: the model's")
    parser.set_defaults(func=run)


def read_any_map(path: str, scale: float) -> SegmentMap:
    """Read with ``romap.io.formats.read_map`` when available, else the paper format."""
    try:
        from romap.io.formats import read_map  # noqa: PLC0415  (foundation module)
    except ImportError:
        from romap.io.paper_format import read_paper_map  # noqa: PLC0415

        if Path(path).suffix.lower() != ".map":
            raise InputError(path, "only .map files can be read by this romap build") from None
        return read_paper_map(path, scale)
    return read_map(path, scale=scale)


def write_json(seg_map: SegmentMap, path: str) -> None:
    """Write the romap JSON map; ``romap.io.formats.write_map`` when present, else the same
    document (format ``romap-map`` version 1) written here."""
    try:
        from romap.io.formats import write_map  # noqa: PLC0415
    except ImportError:
        atomic_write_text(path, json.dumps(map_document(seg_map)) + "\n")
        return
    if Path(path).suffix.lower() != ".json":
        raise InputError(path, "--out must be a .json file")
    write_map(seg_map, path)


def map_document(seg_map: SegmentMap) -> dict:
    """The romap JSON map document of issue 2 (fallback writer)."""
    sides = {LEFT: "left", RIGHT: "right"}
    labels, truth = array_to_codes(seg_map.labels), array_to_codes(seg_map.true_labels)
    segments = []
    for i, seg_id in enumerate(seg_map.ids):
        hall = int(seg_map.hallways[i])
        segments.append({
            "id": seg_id, "start": [float(v) for v in seg_map.starts[i]],
            "end": [float(v) for v in seg_map.ends[i]],
            "hallway": None if hall == NO_HALLWAY else hall,
            "side": sides.get(int(seg_map.sides[i])), "label": labels[i],
            "true_label": truth[i],
            "marginals": None if seg_map.marginals is None else [
                float(p) for p in seg_map.marginals[i]],
        })
    hallways = [{"id": int(h), "origin": list(f.origin), "axis": list(f.axis),
                 "width": f.width} for h, f in sorted(seg_map.frames.items())]
    return {"format": "romap-map", "version": 1, "frame": seg_map.frame,
            "units": seg_map.units, "source": seg_map.source, "hallways": hallways,
            "segments": segments}


def run(args: argparse.Namespace) -> int:
    labeler = Labeler.load(args.model)
    labeler.seed = args.seed
    for name, value in (("n_chains", args.chains), ("n_sweeps", args.sweeps),
                        ("burn_in", args.burn_in)):
        if value is not None:
            setattr(labeler, name, value)
    if args.plot is not None:
        try:
            from romap.plot import plot_map  # noqa: PLC0415
        except ImportError:
            msg = "--plot needs romap.plot, which this romap build lacks"
            raise RomapError(msg) from None
    seg_map = read_any_map(args.map, args.scale)
    labelled = labeler.predict(seg_map)
    write_json(labelled, args.out)
    if args.plot is not None:
        plot_map(labelled, args.plot)
    n = len(labelled)
    if labelled.has_truth and n:
        acc = float((labelled.labels == labelled.true_labels).mean())
        print(f"labelled {n} segments of {args.map}: accuracy {acc:.1%} against the true labels")
    else:
        print(f"labelled {n} segments of {args.map}")
    return 0
