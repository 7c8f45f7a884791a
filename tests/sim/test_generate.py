"""The hallway generator: reproducible by seed, inside its style's ranges, clear path."""

from __future__ import annotations

import numpy as np
import pytest

from romap.errors import RomapError
from romap.sim import STYLES, generate_world, get_style
from romap.sim.generate import CLEARANCE
from romap.sim.truth import point_segment_distance
from romap.sim.world_io import format_world


@pytest.mark.parametrize("style", sorted(STYLES))
def test_same_seed_same_world_other_seed_other_world(style: str) -> None:
    assert format_world(generate_world(style, seed=5)) == format_world(generate_world(style, 5))
    assert format_world(generate_world(style, seed=5)) != format_world(generate_world(style, 6))


@pytest.mark.parametrize("style", sorted(n for n, st in STYLES.items() if st.layout == "hallway"))
@pytest.mark.parametrize("seed", [0, 1, 2])
def test_worlds_follow_their_style(style: str, seed: int) -> None:
    st = get_style(style)
    world = generate_world(style, seed=seed)
    hall = world.hallways[0]
    assert st.hallway_width[0] <= hall.frame.width <= st.hallway_width[1]
    assert st.hallway_length[0] <= hall.length <= st.hallway_length[1]
    assert world.doors, "every generated hallway has doors"
    for door in world.doors:
        widths = st.double_door_width if door.leaves == 2 else st.door_width
        depths = st.double_recess_depth if door.leaves == 2 else st.recess_depth
        assert widths[0] - 1e-9 <= door.width <= widths[1] + 1e-9
        assert depths[0] <= door.depth <= depths[1]
        # the recess mouth lies on the side wall, the recess goes away from the centre line
        uv = hall.frame.to_frame(np.array([door.start, door.end]))
        np.testing.assert_allclose(np.abs(uv[:, 1]), hall.frame.width / 2, atol=1e-9)
        out = np.asarray(door.outward) @ np.asarray(hall.frame.normal)
        assert np.sign(out) == np.sign(uv[0, 1])
    # nothing stands within the clearance of the robot's path
    surf = world.surfaces()
    d, _ = point_segment_distance(world.trajectory[:, 1:3], surf.starts, surf.ends)
    assert d.min() >= CLEARANCE - 0.1 - 1e-9  # robot wanders at most 0.08 m off the centre


def test_university_has_deep_double_doors_lab_has_clutter() -> None:
    uni = [generate_world("university", seed=s) for s in range(4)]
    doubles = [d for w in uni for d in w.doors if d.leaves == 2]
    assert len(doubles) >= 8 and min(d.depth for d in doubles) >= 0.3
    lab = [generate_world("lab", seed=s) for s in range(4)]
    office = [generate_world("office", seed=s) for s in range(4)]
    per_m = [sum(len(w.clutter) for w in ws) / sum(w.hallways[0].length for w in ws)
             for ws in (lab, office)]
    assert per_m[0] > 2 * per_m[1]


def test_unknown_style_and_parameter() -> None:
    with pytest.raises(RomapError,
                       match="unknown style 'mall', expected one of building, lab, office"):
        generate_world("mall")
    with pytest.raises(RomapError, match="unknown style parameter"):
        generate_world("office", door_colour=(1, 2))
    short = generate_world("office", seed=0, hallway_length=(12.0, 12.0))
    assert short.hallways[0].length == 12.0


@pytest.mark.parametrize("length", [float("inf"), float("nan"), 1e7, 600.0, 0.0])
def test_hallway_lengths_that_cannot_finish_are_refused(length: float) -> None:
    with pytest.raises(RomapError, match="hallway_length must be a range within"):
        generate_world("office", seed=0, hallway_length=(length, length))


def test_check_hallway_length() -> None:
    from romap.sim.generate import check_hallway_length  # noqa: PLC0415

    assert check_hallway_length(500) == 500.0 and check_hallway_length(5.0) == 5.0
    for bad in (4.9, 500.5, float("inf"), float("nan")):
        with pytest.raises(RomapError, match=r"^--length must be between 5 and 500 metres"):
            check_hallway_length(bad, "--length")
