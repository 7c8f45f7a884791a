"""Randomised worlds: every hallway drawn from its own random style, for training data.

The fixed styles (:mod:`.styles`) imitate three kinds of building. Training data must also
cover doors no shared map has, so :func:`randomised_style` draws a style per world from broad
ranges (fixed here beforehand, not fitted to any test building), and :func:`randomised_world`
generates a hallway of it:

* single doors 0.7-1.1 m wide, double doors 1.2-2.0 m (share 0-60%);
* recess depths: single doors 0-0.3 m, double doors 0-0.6 m, each world its own sub-range;
* open doors 0-40%, pairs of doors 0-40%, crossing corridors 0-0.2 per 10 m;
* clutter 0-3 items per 10 m with a random mix of boxes, bins, furniture and people;
* hallway widths 1.5-2.6 m, lengths 20-40 m.
"""

from __future__ import annotations

import numpy as np

from romap.sim.generate import generate_world
from romap.sim.styles import Style
from romap.sim.world import World

#: Name of the randomised style (``World.style`` of its worlds).
RANDOM_STYLE = "random"
#: Spawn key separating the style draw from the world's own random stream.
_STYLE_STREAM = 7


def _sub_range(rng: np.random.Generator, lo: float, hi: float,
               min_span: float) -> tuple[float, float]:
    """A random sub-interval of ``[lo, hi]`` at least ``min_span`` wide."""
    a = float(rng.uniform(lo, hi - min_span))
    b = float(rng.uniform(a + min_span, hi))
    return (a, b)


def randomised_style(seed: int) -> Style:
    """The random style of world ``seed`` (reproducible)."""
    rng = np.random.default_rng(np.random.SeedSequence(seed, spawn_key=(_STYLE_STREAM,)))
    mix = rng.dirichlet(np.ones(4))
    return Style(
        name=RANDOM_STYLE,
        description="randomised training world: door widths 0.7-2.0 m, recesses 0-0.6 m, "
        "double and open doors, clutter",
        hallway_width=_sub_range(rng, 1.5, 2.6, 0.2),
        hallway_length=(20.0, 40.0),
        door_width=_sub_range(rng, 0.7, 1.1, 0.1),
        double_door_width=_sub_range(rng, 1.2, 2.0, 0.2),
        double_share=float(rng.uniform(0.0, 0.6)),
        recess_depth=_sub_range(rng, 0.0, 0.3, 0.05),
        double_recess_depth=_sub_range(rng, 0.0, 0.6, 0.1),
        wall_between_doors=(float(rng.uniform(0.8, 2.0)), float(rng.uniform(3.0, 7.0))),
        pair_share=float(rng.uniform(0.0, 0.4)),
        open_share=float(rng.uniform(0.0, 0.4)),
        crossings_per_10m=float(rng.uniform(0.0, 0.2)),
        clutter_per_10m=float(rng.uniform(0.0, 3.0)),
        clutter_mix=dict(zip(("box", "bin", "furniture", "person"), map(float, mix),
                             strict=True)),
    )


def randomised_world(seed: int, **overrides: object) -> World:
    """A hallway of :func:`randomised_style` ``(seed)``; overrides as for ``generate_world``."""
    return generate_world(randomised_style(seed), seed=seed, **overrides)
