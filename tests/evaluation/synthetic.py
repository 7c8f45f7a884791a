"""Small labelled synthetic hallways for tests: walls on both sides, indented doors, clutter."""

from __future__ import annotations

import numpy as np

from romap.evaluation import Environment
from romap.hallways.frames import assign_hallway_frames
from romap.labels import Label
from romap.segment_map import SegmentMap


def synthetic_hallway(rng: np.random.Generator, n_doors: int = 3, n_others: int = 2,
                      half_width: float = 1.0) -> SegmentMap:
    """A straight hallway along x: wall pieces between doors (indented 0.1 m), and clutter."""
    starts, ends, labels = [], [], []
    for side in (1.0, -1.0):
        x = 0.0
        for _ in range(n_doors):
            wall = rng.uniform(1.5, 3.0)
            starts.append((x, side * half_width))
            ends.append((x + wall, side * half_width))
            labels.append(Label.WALL)
            x += wall + 0.05
            door = rng.uniform(0.8, 0.95)
            starts.append((x, side * (half_width + 0.1)))
            ends.append((x + door, side * (half_width + 0.1)))
            labels.append(Label.DOOR)
            x += door + 0.05
        starts.append((x, side * half_width))
        ends.append((x + 2.0, side * half_width))
        labels.append(Label.WALL)
    for _ in range(n_others):
        x0 = rng.uniform(0.5, 8.0)
        y0 = rng.uniform(-0.6, 0.6)
        angle = rng.uniform(0, np.pi)
        length = rng.uniform(0.1, 0.4)
        starts.append((x0, y0))
        ends.append((x0 + length * np.cos(angle), y0 + length * np.sin(angle)))
        labels.append(Label.OTHER)
    seg_map = SegmentMap.from_arrays(np.asarray(starts), np.asarray(ends),
                                     true_labels=np.asarray(labels, dtype=np.int8))
    return assign_hallway_frames(seg_map)


def synthetic_environments(n: int = 3, seed: int = 0, hallways: int = 2) -> list[Environment]:
    """``n`` environments named e0, e1, ... with ``hallways`` hallways each."""
    rng = np.random.default_rng(seed)
    return [Environment(f"e{k}", tuple(synthetic_hallway(rng, n_doors=int(rng.integers(2, 4)))
                                       for _ in range(hallways))) for k in range(n)]
