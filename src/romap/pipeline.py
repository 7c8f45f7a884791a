"""From a robot log to hallway segment maps, and on to labelled maps with pictures.

``extract_map`` runs: read the log (CARMEN or ROS bag) -> per-scan line extraction
(:mod:`romap.scans.extract`) -> fusion across scans (:mod:`romap.scans.fusion`) -> the scans
ray-cast into an occupancy grid (:mod:`romap.grids.from_scans`) -> regions: hallways, rooms and
halls, every segment in one (:mod:`romap.regions`). ``map_log`` adds labelling of every region
with a :class:`romap.labeler.Labeler` (imported lazily, so extraction works without the model)
and writes the map JSON, one picture per hallway and an overview.
"""

from __future__ import annotations

import tempfile
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np

from romap.errors import InputError
from romap.grids.from_scans import RasterParams, rasterise_scans
from romap.hallways.detect import HallwayParams
from romap.hallways.trajectory import TrajectoryParams
from romap.io.formats import write_map
from romap.labelling import (  # hallway_seed, label_hallways, resolve_labeler: re-exported
    SupportsPredict,
    hallway_seed,  # noqa: F401
    label_hallways,
    resolve_labeler,
)
from romap.regions import Doorway, RegionParams, RegionResult, find_regions
from romap.scan_log import ScanLog
from romap.scans.extract import ExtractParams, extract_lines
from romap.scans.fusion import FusionParams, fuse_lines
from romap.segment_map import NO_REGION, SegmentMap


@dataclass(frozen=True)
class PipelineParams:
    """The parameters of every stage (see each class for units and defaults).

    ``regions`` holds the hallway and trajectory parameters region finding uses; ``trajectory``
    and ``hallways`` are the round-one hallway detector's (:mod:`romap.hallways.detect`), kept
    for callers that run it directly.
    """

    extract: ExtractParams = field(default_factory=ExtractParams)
    fusion: FusionParams = field(default_factory=FusionParams)
    trajectory: TrajectoryParams = field(default_factory=TrajectoryParams)
    hallways: HallwayParams = field(default_factory=HallwayParams)
    raster: RasterParams = field(default_factory=RasterParams)
    regions: RegionParams = field(default_factory=RegionParams)


def load_log(log: str | Path | ScanLog, *, progress: bool = False,
             **options: Any) -> ScanLog:
    """A :class:`ScanLog` from a robot log, or ``log`` itself if it is one.

    A ROS bag (``.bag`` file, ROS 2 folder or ``.db3``/``.mcap`` file) is read with
    :func:`romap.io.rosbag.read_rosbag`, anything else as a CARMEN log (plain or compressed);
    ``options`` go to the reader (see :func:`romap.io.logs.read_log`).
    """
    if isinstance(log, ScanLog):
        return log
    from romap.io.logs import read_log  # noqa: PLC0415  (readers loaded on demand)

    return read_log(Path(log), progress=progress, **options)


def trajectory_of(log: ScanLog) -> np.ndarray:
    """(S, 2) positions of the robot at its scans, the path hallways are found from."""
    return log.robot_poses[:, :2].copy()


def extract_regions(log: str | Path | ScanLog, params: PipelineParams | None = None, *,
                    progress: bool = False, **stage_params: Any) -> RegionResult:
    """The building's fused segment map with its regions (see :func:`extract_map`), and the
    occupancy grid partition, doorways and notes of region finding."""
    p = replace(params or PipelineParams(), **stage_params)
    scan_log = load_log(log, progress=progress)
    if len(scan_log) == 0:
        raise InputError(scan_log.source or None, "the log holds no laser scans")
    lines = extract_lines(scan_log, p.extract)
    seg_map = fuse_lines(lines, p.fusion, source=scan_log.source)
    if len(seg_map) == 0:
        return RegionResult(replace(seg_map, regions=np.zeros(0, dtype=np.int64)),
                            np.zeros((0, 0), dtype=np.int64))
    grid = rasterise_scans(scan_log, p.raster)
    return find_regions(grid, seg_map, trajectory_of(scan_log), p.regions)


def extract_map(log: str | Path | ScanLog, params: PipelineParams | None = None, *,
                progress: bool = False, **stage_params: Any) -> SegmentMap:
    """The building's fused segment map with regions, hallways, sides and frames.

    Stage parameters may be given whole (``params``) or per stage as keywords ``extract=``,
    ``fusion=``, ``raster=``, ``regions=`` (overriding ``params``).
    """
    return extract_regions(log, params, progress=progress, **stage_params).seg_map


def region_summary(seg_map: SegmentMap) -> str:
    """``H hallways, R rooms, K halls`` (and segments in no region) of a map with regions."""
    kinds = [r.kind for r in seg_map.region_table.values()]
    text = (f"{kinds.count('hallway')} hallways, {kinds.count('room')} rooms, "
            f"{kinds.count('hall')} halls")
    if seg_map.regions is not None:
        loose = int(np.sum(seg_map.regions == NO_REGION))
        if loose:
            text += f", {loose} segments in no region (unlabelled)"
    return text


def write_map_json(seg_map: SegmentMap, path: str | Path, *,
                   misalignment_score: float | None = None,
                   doorways: Sequence[Doorway] = ()) -> None:
    """Write the map as a romap JSON document (atomically), with the misalignment score of
    :func:`misalignment_of` and region finding's doorways when given."""
    write_map(seg_map, path, misalignment_score=misalignment_score, doorways=doorways)


def align_scans(log: ScanLog, *, progress: bool = False) -> tuple[ScanLog, list[str]]:
    """The log with corrected poses (:func:`romap.align.align_log`, needs ``romap[slam]``) and
    the alignment's warnings (one line each)."""
    from romap.align import align_log  # noqa: PLC0415  (optional libraries on demand)

    result = align_log(log, progress=progress)
    return result.log, result.warnings


def misalignment_of(log: ScanLog, seg_map: SegmentMap) -> float:
    """Share of the log's returns within 5 cm of a segment of the map fused from it
    (:func:`romap.align.score.misalignment_score`; low means misaligned scans)."""
    from romap.align.score import misalignment_score  # noqa: PLC0415

    return misalignment_score(log, seg_map)


def _plot_one_hallway(seg_map: SegmentMap, h: int, path: Path) -> None:
    """Figure-1 style picture of hallway ``h`` (PNG, SVG or PDF by extension)."""
    from romap.plot import plot_map  # noqa: PLC0415  (matplotlib on demand)

    hallway = seg_map.hallway(h)
    plot_map(hallway, path, show_truth=hallway.has_truth,
             title=f"{Path(seg_map.source).name}: hallway L{h}, "
             f"width {seg_map.frames[h].width:.2f} m")


#: What ``map_log(pictures=...)`` draws: everything, only the overview, or nothing.
PICTURE_CHOICES = ("all", "overview", "none")


@dataclass
class MapResult:
    """What ``map_log`` produced: the map, the files written (``overview_path`` None and
    ``hallway_paths`` empty when pictures were not asked for) and region finding's notes."""

    seg_map: SegmentMap
    map_path: Path
    overview_path: Path | None
    hallway_paths: list[Path]
    n_scans: int = 0
    skipped: dict[str, int] = field(default_factory=dict)
    misalignment_score: float = float("nan")
    warnings: list[str] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)
    region_paths: list[Path] = field(default_factory=list)


def prepare_out_dir(out_dir: str | Path) -> Path:
    """Create the output folder (and parents) and check that files can be written in it;
    ``InputError`` naming the folder otherwise (before any long work)."""
    out = Path(out_dir)
    try:
        out.mkdir(parents=True, exist_ok=True)
        with tempfile.TemporaryFile(dir=out):
            pass
    except OSError as err:
        raise InputError(out, f"cannot create output folder: {err.strerror or err}") from None
    return out


def map_log(log: str | Path | ScanLog, out_dir: str | Path,
            model: str | Path | SupportsPredict | None = None, *,
            params: PipelineParams | None = None, progress: bool = False,
            image_format: str = "png", log_options: dict[str, Any] | None = None,
            points: bool = False, pictures: str = "all", align: bool = False) -> MapResult:
    """Extract, label every region, and write ``map.json``, ``overview.EXT``, ``hallway_H.EXT``
    and ``room_R.EXT`` / ``hall_R.EXT`` (one per room and hall).

    ``pictures`` (one of :data:`PICTURE_CHOICES`): ``all``, ``overview`` (no hallway, room or
    hall pictures, which cost most of the drawing on a large building) or ``none``.

    ``model`` is a model file, a labeller object with ``predict``, or None for the default model
    shipped with romap. The output folder and the model are checked before extraction.
    ``log_options`` go to the log reader (:func:`load_log`); ``points`` draws the laser points
    behind the overview's segments. ``align`` corrects the log's poses first
    (:func:`align_scans`). The map's misalignment score is written into map.json and returned;
    ``warnings`` hold the alignment's warnings.
    """
    if pictures not in PICTURE_CHOICES:
        msg = f"pictures must be one of {', '.join(PICTURE_CHOICES)}, got {pictures!r}"
        raise ValueError(msg)
    out = prepare_out_dir(out_dir)
    labeler = resolve_labeler(model)
    scan_log = load_log(log, progress=progress, **(log_options or {}))
    warnings: list[str] = []
    if align:
        scan_log, warnings = align_scans(scan_log, progress=progress)
    found = extract_regions(scan_log, params)
    score = misalignment_of(scan_log, found.seg_map)
    seg_map = label_hallways(found.seg_map, labeler, progress=progress)
    map_path = out / "map.json"
    write_map_json(seg_map, map_path, misalignment_score=score, doorways=found.doorways)
    overview = out / f"overview.{image_format}"
    hallway_paths: list[Path] = []
    if pictures == "none":
        return MapResult(seg_map, map_path, None, hallway_paths, n_scans=len(scan_log),
                         skipped=dict(scan_log.skipped), misalignment_score=score,
                         warnings=warnings, notes=found.notes)
    from romap.plot.overview import plot_overview  # noqa: PLC0415  (matplotlib on demand)

    plot_overview(seg_map, overview, trajectory=trajectory_of(scan_log),
                  points=scan_log.all_points() if points else None,
                  doorways=np.array([d.centre for d in found.doorways]).reshape(-1, 2),
                  title=f"{Path(scan_log.source).name}: {len(seg_map)} segments, "
                  f"{region_summary(seg_map)}")
    for h in seg_map.hallway_ids if pictures == "all" else ():
        picture = out / f"hallway_{h}.{image_format}"
        _plot_one_hallway(seg_map, h, picture)
        hallway_paths.append(picture)
    region_paths = _plot_rooms(seg_map, found, out, image_format) if pictures == "all" else []
    return MapResult(seg_map, map_path, overview, hallway_paths, n_scans=len(scan_log),
                     skipped=dict(scan_log.skipped), misalignment_score=score,
                     warnings=warnings, notes=found.notes, region_paths=region_paths)


def _plot_rooms(seg_map: SegmentMap, found: RegionResult, out: Path,
                image_format: str) -> list[Path]:
    """One picture per room and hall (``room_R.EXT``, ``hall_R.EXT``), with its doorways."""
    from romap.plot.regions import plot_region  # noqa: PLC0415  (matplotlib on demand)

    paths = []
    for rid, region in sorted(seg_map.region_table.items()):
        if region.kind == "hallway":
            continue
        picture = out / f"{region.kind}_{rid}.{image_format}"
        doors = [d.centre for d in found.doorways if rid in d.regions]
        plot_region(seg_map, rid, picture, doorways=doors)
        paths.append(picture)
    return paths
