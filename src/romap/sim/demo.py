"""The end-to-end demo: simulate a hallway, extract its map from the log, label it, score it.

Used by ``romap demo`` and by the end-to-end tests. Every stage is the one a real log goes
through: the simulated scans are written as a CARMEN log and read back with the CARMEN reader,
extracted and fused by :func:`romap.pipeline.extract_map` and labelled hallway by hallway with a
:class:`romap.labeler.Labeler` (the shipped default model unless another is given). Truth comes
from the world by :func:`romap.sim.truth.assign_truth`, restricted to surfaces the laser saw.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from romap import pipeline
from romap.errors import RomapError
from romap.segment_map import NO_HALLWAY, SegmentMap
from romap.sim.generate import generate_world
from romap.sim.laser import Scanner
from romap.sim.region_scores import corridor_scores
from romap.sim.run import SimulationFiles, simulate_to_dir
from romap.sim.styles import get_style
from romap.sim.truth import (
    assign_truth,
    associate,
    detection_scores,
    extraction_scores,
    hit_counts,
    in_hallway_band,
    labelling_scores,
)
from romap.sim.world import World

#: Hallway length of the demo (metres): long enough for a dozen doors, short enough to be quick.
DEMO_LENGTH = 30.0


@dataclass
class DemoResult:
    """Everything the demo produced."""

    world: World
    files: SimulationFiles
    seg_map: SegmentMap  # extracted, with true labels and (when labelled) predicted labels
    extraction: dict[str, Any]
    labelling: dict[str, Any] | None
    detection: dict[str, dict[str, int]] | None
    map_path: Path
    picture_path: Path


def extract_with_truth(world: World, files: SimulationFiles) -> tuple[SegmentMap, dict[str, Any]]:
    """Read the written log back, extract the map, attach true labels, score the extraction."""
    log = pipeline.load_log(files.log_path)
    seg_map = pipeline.extract_map(log)
    sim = files.simulated
    hits = hit_counts(sim.hits, sim.log.beam_ranges, len(sim.surfaces))
    seg_map, _ = assign_truth(seg_map, sim.surfaces, visible=hits > 0)
    in_hallway = seg_map.hallways != NO_HALLWAY
    scores: dict[str, Any] = {}
    if in_hallway.any():
        scores = extraction_scores(seg_map.subset(in_hallway), sim.surfaces, hit_counts=hits,
                                   only=in_hallway_band(world, sim.surfaces))
    scores["segments_total"] = len(seg_map)
    return seg_map, scores


def run_demo(out_dir: str | Path, *, style: str = "office", seed: int = 0,
             model: str | Path | Any | None = None, length: float | None = DEMO_LENGTH,
             scanner: Scanner | None = None, label: bool = True) -> DemoResult:
    """Simulate, extract, label and score; writes the simulation files, ``map.json`` and
    ``demo.png`` into ``out_dir``. With ``label=False`` the map is written unlabelled and
    ``labelling`` is None; otherwise a missing model raises :class:`RomapError`. ``model`` is
    resolved by :func:`romap.pipeline.resolve_labeler` (a file, an object with ``predict`` or
    None for the shipped default model)."""
    labeler = pipeline.resolve_labeler(model) if label else None  # first: a bad model fails now
    if labeler is None and label:
        msg = ("no labelling model: this installation ships no default model "
               "(romap.learning.default_model); pass --model MODEL.json")
        raise RomapError(msg)
    building = get_style(style).layout == "building"
    overrides = {} if length is None or building else {"hallway_length": (length, length)}
    world = generate_world(style, seed=seed, **overrides)
    out = Path(out_dir)
    files = simulate_to_dir(world, out, scanner=scanner, seed=seed)
    seg_map, extraction = extract_with_truth(world, files)
    labelling = detection = None
    if labeler is not None:
        seg_map = pipeline.label_hallways(seg_map, labeler)
        labelled = seg_map.labels >= 0
        if not building:  # hallway styles score their hallway (room walls are Other there)
            labelled &= seg_map.hallways != NO_HALLWAY
        labelling = labelling_scores(seg_map.true_labels[labelled], seg_map.labels[labelled])
        detection = object_detection(world, files, seg_map.subset(labelled))
    map_path = out / "map.json"
    pipeline.write_map_json(seg_map, map_path)
    picture = out / "demo.png"
    from romap.plot import save_figure  # noqa: PLC0415  (matplotlib only when drawing)
    from romap.sim.plot import world_figure  # noqa: PLC0415

    acc = "" if labelling is None else f"; labelling accuracy {labelling['accuracy']:.1%}"
    if building:
        from romap.plot.overview import plot_overview  # noqa: PLC0415

        plot_overview(seg_map, picture, trajectory=files.simulated.true_poses[:, :2],
                      title=f"simulated building (seed {seed}): "
                      f"{pipeline.region_summary(seg_map)}{acc}")
        return DemoResult(world, files, seg_map, extraction, labelling, detection, map_path,
                          picture)
    fig = world_figure(world, files.simulated.log, seg_map=seg_map.subset(
        seg_map.hallways != NO_HALLWAY), title=f"simulated {style} hallway (seed {seed}): "
        f"true world, trajectory and a few scans{acc}", crop=1.5)
    save_figure(fig, picture)
    return DemoResult(world, files, seg_map, extraction, labelling, detection, map_path, picture)


def object_detection(world: World, files: SimulationFiles,
                     labelled: SegmentMap) -> dict[str, dict[str, int]]:
    """:func:`~romap.sim.truth.detection_scores` of labelled segments against the world's
    visible surfaces in the hallway band."""
    sim = files.simulated
    hits = hit_counts(sim.hits, sim.log.beam_ranges, len(sim.surfaces))
    assoc = associate(labelled, sim.surfaces, visible=hits > 0)
    return detection_scores(labelled, sim.surfaces, assoc, hit_counts=hits,
                            only=in_hallway_band(world, sim.surfaces))


def format_report(result: DemoResult) -> list[str]:
    """The lines ``romap demo`` prints."""
    w, ex = result.world, result.extraction
    if get_style(w.style).layout == "building":
        return _building_report(result)
    lines = [f"simulated {w.style} hallway {w.name}: {w.hallways[0].length:.0f} m, "
             f"{len(w.doors)} doors, {len(w.clutter)} clutter objects; "
             f"{len(result.files.simulated.log)} scans -> {result.files.log_path}"]
    if "surfaces" in ex:
        lines.append(f"extraction: {ex['segments']} segments in the hallway "
                     f"({ex['segments_total']} in all); of {ex['surfaces']} visible world "
                     f"surfaces {ex['recovered']} recovered, {ex['split']} split, "
                     f"{ex['merged']} merged, {ex['missed']} missed")
        by = ex["by_label"]
        lines.append("  by label (recovered/visible): " + ", ".join(
            f"{code} {by[code]['recovered']}/{by[code]['surfaces']}" for code in "WDO"))
    lab = result.labelling
    if lab is None:
        lines.append("labelling: skipped (no model)")
    else:
        c = np.array(lab["confusion"])
        lines.append(f"labelling accuracy against the truth: {lab['accuracy']:.1%} "
                     f"of {lab['segments']} segments")
        lines.append("  confusion (rows true W D O, columns predicted): "
                     + " | ".join(" ".join(f"{v:3d}" for v in row) for row in c))
    if result.detection is not None:
        d = result.detection
        lines.append("objects found (half their length under segments labelled so): "
                     + ", ".join(f"{name} {d[code]['detected']}/{d[code]['visible']}"
                                 for code, name in (("W", "walls"), ("D", "doors"),
                                                    ("O", "others"))))
    lines.append(f"wrote {result.map_path} and {result.picture_path}")
    return lines


def _building_report(result: DemoResult) -> list[str]:
    """The lines ``romap demo --style building`` prints: regions, corridors, accuracy."""
    w, m = result.world, result.seg_map
    n_open = sum(d.is_open for d in w.doors)
    sc = corridor_scores(m, w.hallways)
    lines = [f"simulated building {w.name}: {len(w.hallways)} straight corridor pieces, "
             f"{len(w.doors)} doors ({n_open} open), {len(w.clutter)} clutter objects; "
             f"{len(result.files.simulated.log)} scans -> {result.files.log_path}",
             f"regions: {pipeline.region_summary(m)}; corridor pieces found {sc.found}/"
             f"{sc.present} ({sc.spurious} spurious hallways); {len(m)} segments"]
    lab = result.labelling
    if lab is None:
        lines.append("labelling: skipped (no model)")
    else:
        right = m.labels == m.true_labels
        hall, room = m.hallways >= 0, (m.regions >= 0) & (m.hallways < 0)
        share = [f"{name} {right[k].mean():.1%} of {int(k.sum())}" for name, k in
                 (("hallways", hall), ("rooms and halls", room)) if k.any()]
        lines.append(f"labelling accuracy against the truth: {lab['accuracy']:.1%} of "
                     f"{lab['segments']} labelled segments ({', '.join(share)})")
        c = np.array(lab["confusion"])
        lines.append("  confusion (rows true W D O, columns predicted): "
                     + " | ".join(" ".join(f"{v:3d}" for v in row) for row in c))
    lines.append(f"wrote {result.map_path} and {result.picture_path}")
    return lines
