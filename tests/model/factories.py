"""Synthetic hallways for tests: two walls at v = ±1 m with recessed doors and clutter."""

from __future__ import annotations

import numpy as np

from romap.hallways.frames import assign_hallway_frames
from romap.labels import Label
from romap.model import RomapModel
from romap.segment_map import SegmentMap


def synthetic_map(rng: np.random.Generator, n: int, n_hallways: int = 1,
                  angle: float = 0.3) -> SegmentMap:
    """``n`` segments per hallway along a rotated hallway, with true labels, sides, frames."""
    starts, ends, halls, labels = [], [], [], []
    rot = np.array([[np.cos(angle), -np.sin(angle)], [np.sin(angle), np.cos(angle)]])
    for h in range(n_hallways):
        x = 0.0
        for i in range(n):
            side = 1.0 if i % 2 == 0 else -1.0
            kind = rng.choice(3, p=[0.5, 0.3, 0.2])
            if kind == Label.WALL:
                length = rng.uniform(0.5, 3.0)
                y = side * (1.0 + rng.normal(0, 0.02))
                a, b = (x, y), (x + length, y + rng.normal(0, 0.01))
            elif kind == Label.DOOR:
                length = rng.normal(0.9, 0.05)
                y = side * (1.0 + rng.uniform(0.05, 0.2))
                a, b = (x, y), (x + length, y)
            else:
                length = rng.uniform(0.1, 0.6)
                y = side * rng.uniform(0.3, 1.2)
                t = rng.uniform(0, np.pi)
                a, b = (x, y), (x + length * np.cos(t), y + length * np.sin(t))
            x += 0.5 * length + rng.uniform(0.0, 0.3)
            off = np.array([0.0, 20.0 * h])
            starts.append(rot @ np.asarray(a) + off)
            ends.append(rot @ np.asarray(b) + off)
            halls.append(h)
            labels.append(int(kind))
    seg_map = SegmentMap.from_arrays(np.array(starts), np.array(ends), hallways=halls,
                                     true_labels=labels)
    return assign_hallway_frames(seg_map)


def fitted_model(features: str = "all", seed: int = 0, scale: float = 1.0) -> RomapModel:
    """A model with sub-models fitted on synthetic maps and random weights (``scale`` std)."""
    rng = np.random.default_rng(seed)
    model = RomapModel.from_feature_set(features)
    model.fit_submodels([synthetic_map(rng, 40) for _ in range(3)])
    model.weights = model.initial_weights() + rng.normal(0, scale, model.n_features)
    return model


def recessed_map(rng: np.random.Generator, n_doors: int = 4, angle: float = 0.2) -> SegmentMap:
    """A hallway (walls at v = ±1 m) whose doors sit in recesses 0.1-0.6 m deep, each recess
    with zero, one or two extracted jambs (Other), wall runs between them, some clutter."""
    rot = np.array([[np.cos(angle), -np.sin(angle)], [np.sin(angle), np.cos(angle)]])
    rows: list[tuple[tuple[float, float], tuple[float, float], int]] = []
    for side in (1.0, -1.0):
        x = 0.0
        for _ in range(n_doors):
            run = rng.uniform(1.0, 3.0)
            rows.append(((x, side), (x + run, side + rng.normal(0, 0.01)), int(Label.WALL)))
            x += run + rng.uniform(0.0, 0.05)
            width, depth = rng.uniform(0.8, 1.9), rng.uniform(0.1, 0.6)
            back = side * (1.0 + depth)
            rows.append(((x, back), (x + width, back), int(Label.DOOR)))
            jambs = rng.integers(0, 3)
            if jambs >= 1:
                rows.append(((x, side), (x, back), int(Label.OTHER)))
            if jambs == 2:
                rows.append(((x + width, side), (x + width, back), int(Label.OTHER)))
            x += width + rng.uniform(0.0, 0.05)
            if rng.random() < 0.3:  # a box against the wall
                rows.append(((x + 0.2, side * 0.7), (x + 0.6, side * 0.7), int(Label.OTHER)))
    starts = np.array([rot @ np.asarray(r[0]) for r in rows])
    ends = np.array([rot @ np.asarray(r[1]) for r in rows])
    seg_map = SegmentMap.from_arrays(starts, ends, hallways=[0] * len(rows),
                                     true_labels=[r[2] for r in rows])
    return assign_hallway_frames(seg_map)
