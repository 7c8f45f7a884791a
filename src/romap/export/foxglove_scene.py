"""Foxglove export: the labelled map as a ``foxglove.SceneUpdate`` in an MCAP file.

Written with the Foxglove SDK (``pip install 'romap[foxglove]'``). One message on topic
``/romap/map`` holds one scene entity per label (a line list coloured like romap's pictures),
one with the hallway/region outlines and one with text labels (region names, door ids), all in
the map's frame (``seg_map.frame``, metres, z = 0). Open the file in Foxglove and add a 3D panel.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path
from typing import Any

import numpy as np

from romap.errors import InputError, RomapError
from romap.export.outlines import region_outlines
from romap.labels import UNLABELLED, Label
from romap.segment_map import SegmentMap

TOPIC = "/romap/map"
#: RGBA per label value, matching ``romap.plot.style`` (walls black, doors red, others green).
LABEL_RGBA = {
    int(Label.WALL): (0.1, 0.1, 0.1, 1.0),
    int(Label.DOOR): (0.84, 0.15, 0.16, 1.0),
    int(Label.OTHER): (0.17, 0.63, 0.17, 1.0),
    UNLABELLED: (0.5, 0.5, 0.5, 1.0),
}
_NAMES = {int(label): label.name.capitalize() for label in Label} | {UNLABELLED: "Unlabelled"}
_THICKNESS = {int(Label.DOOR): 0.08}
OUTLINE_RGBA = (0.12, 0.47, 0.71, 0.8)


def _foxglove() -> Any:
    try:
        import foxglove  # noqa: PLC0415
        import foxglove.channels  # noqa: PLC0415
        import foxglove.messages  # noqa: PLC0415
    except ImportError as err:
        msg = ("writing .mcap needs the Foxglove SDK: pip install 'romap[foxglove]' "
               f"(import failed: {err})")
        raise RomapError(msg) from err
    return foxglove


def _point(fg: Any, xy: np.ndarray) -> Any:
    return fg.messages.Point3(x=float(xy[0]), y=float(xy[1]), z=0.0)


def _pose(fg: Any, xy: np.ndarray) -> Any:
    position = fg.messages.Vector3(x=float(xy[0]), y=float(xy[1]), z=0.0)
    return fg.messages.Pose(position=position,
                            orientation=fg.messages.Quaternion(x=0.0, y=0.0, z=0.0, w=1.0))


def _color(fg: Any, rgba: tuple[float, float, float, float]) -> Any:
    return fg.messages.Color(r=rgba[0], g=rgba[1], b=rgba[2], a=rgba[3])


def _shown_labels(seg_map: SegmentMap) -> np.ndarray:
    """Predicted labels where there are any, else the true ones (a truth-only map)."""
    return seg_map.labels if np.any(seg_map.labels >= 0) else seg_map.true_labels


def build_scene(seg_map: SegmentMap, fg: Any) -> Any:
    """The ``foxglove.messages.SceneUpdate`` of ``seg_map``."""
    m = fg.messages
    labels = _shown_labels(seg_map)
    origin = np.zeros(2)
    frame = seg_map.frame or "map"
    entities = []
    for code, name in _NAMES.items():
        chosen = np.flatnonzero(labels == code)
        if not len(chosen):
            continue
        points = [_point(fg, p) for i in chosen for p in (seg_map.starts[i], seg_map.ends[i])]
        line = m.LinePrimitive(type=m.LinePrimitiveLineType.LineList, pose=_pose(fg, origin),
                               thickness=_THICKNESS.get(code, 0.04), scale_invariant=False,
                               points=points, color=_color(fg, LABEL_RGBA[code]))
        entities.append(m.SceneEntity(
            frame_id=frame, id=f"segments/{name}", lines=[line],
            metadata=[m.KeyValuePair(key="segments", value=str(len(chosen)))]))
    outlines = region_outlines(seg_map)
    texts = []
    if outlines:
        loops = [m.LinePrimitive(type=m.LinePrimitiveLineType.LineLoop,
                                 pose=_pose(fg, origin), thickness=0.03, scale_invariant=False,
                                 points=[_point(fg, p) for p in outline],
                                 color=_color(fg, OUTLINE_RGBA))
                 for _, _, _, outline in outlines]
        entities.append(m.SceneEntity(frame_id=frame, id="regions", lines=loops))
        texts += [(f"{name} ({kind})" if kind != "hallway" else name, outline.mean(axis=0))
                  for name, _, kind, outline in outlines]
    texts += [(seg_map.ids[i], 0.5 * (seg_map.starts[i] + seg_map.ends[i]))
              for i in np.flatnonzero(labels == int(Label.DOOR))]
    if texts:
        entities.append(m.SceneEntity(frame_id=frame, id="text", texts=[
            m.TextPrimitive(pose=_pose(fg, xy), billboard=True, font_size=14.0,
                            scale_invariant=True, color=_color(fg, (0.0, 0.0, 0.0, 1.0)),
                            text=str(text)) for text, xy in texts]))
    return m.SceneUpdate(entities=entities)


def write_foxglove_scene(seg_map: SegmentMap, path: str | Path) -> None:
    """Write ``seg_map`` as a Foxglove scene to the MCAP file ``path``, atomically."""
    fg = _foxglove()
    target = Path(path)
    try:
        target.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=target.parent)
        os.close(fd)
    except OSError as err:
        raise InputError(path, f"cannot write: {err.strerror or err}") from err
    try:
        scene = build_scene(seg_map, fg)
        context = fg.Context()
        writer = fg.open_mcap(tmp, allow_overwrite=True, context=context)
        channel = fg.channels.SceneUpdateChannel(TOPIC, context=context)
        channel.log(scene, log_time=0)
        writer.close()
        Path(tmp).replace(target)
    except OSError as err:
        raise InputError(path, f"cannot write: {err.strerror or err}") from err
    finally:
        Path(tmp).unlink(missing_ok=True)
