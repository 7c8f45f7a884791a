"""Building styles: parameter ranges of the random hallway generator.

Ranges are ``(low, high)`` and drawn uniformly. They are based on the paper's four labelled maps
(``romap.io.paper_format.read_paper_map`` on ``radish-segments/{a,l,n,u}.map``), measured in
each hallway's own frame:

* hallway widths 1.55-2.40 m (a 1.65, l 1.8-2.15, n 1.75-2.4, u 1.55); lengths 20-68 m;
* single door segments 0.78-0.96 m (median 0.85); closed double doors 1.25-1.34 m (l, n);
* door indentation behind the wall line 0.0-0.17 m, mostly 0.07-0.12 m (l has flush doors);
* doors often in pairs with ~0.45 m of wall between them (u: centre gaps 1.3 m), otherwise
  1.5-5 m of wall; open doors appear as Door segments perpendicular to the wall (u, l);
* Other: boxes and bins 0.25-0.6 m against the walls, furniture 0.5-2.7 m standing 0.3-0.6 m off
  the wall (l), walls of crossing corridors 1-3 m (Other), clutter seen through doors.

The paper's hardest building (its environment 5, not among the shared maps) had wide double doors
with very large indentations; the ``university`` style makes those (1.6-2.0 m, 0.3-0.6 m deep).
"""

from __future__ import annotations

from dataclasses import dataclass, field, fields, replace

from romap.errors import RomapError

Range = tuple[float, float]


@dataclass(frozen=True)
class Style:
    """Parameters of one building style (metres, degrees, probabilities, counts per 10 m)."""

    name: str
    description: str
    hallway_width: Range = (1.5, 1.8)
    hallway_length: Range = (20.0, 35.0)
    door_width: Range = (0.80, 0.90)
    double_door_width: Range = (1.25, 1.40)
    double_share: float = 0.05  #: probability that a door is a double door
    recess_depth: Range = (0.07, 0.12)  #: of single doors
    double_recess_depth: Range = (0.07, 0.12)  #: of double doors
    wall_between_doors: Range = (1.5, 5.0)  #: wall run between two door recesses
    pair_share: float = 0.3  #: probability that the next door follows after a short pair gap
    pair_gap: Range = (0.35, 0.6)  #: wall between the doors of a pair
    open_share: float = 0.15  #: probability that a door is open
    open_angle: Range = (60.0, 100.0)  #: of an open leaf, degrees
    room_depth: Range = (2.5, 5.0)  #: room behind an open door, beyond the recess
    crossings_per_10m: float = 0.1  #: crossing corridors (openings in one side wall)
    crossing_width: Range = (1.5, 2.5)
    clutter_per_10m: float = 1.0  #: expected clutter items per 10 m of hallway (both sides)
    clutter_mix: dict[str, float] = field(
        default_factory=lambda: {"box": 0.4, "bin": 0.3, "furniture": 0.2, "person": 0.1})
    end_walls: bool = True  #: close the hallway at both ends (walls across the axis: Other)
    layout: str = "hallway"  #: ``hallway`` (one corridor) or ``building`` (romap.sim.building)

    def with_overrides(self, **changes: object) -> Style:
        """A copy with some parameters changed; unknown names raise :class:`RomapError`."""
        known = {f.name for f in fields(self)}
        unknown = sorted(set(changes) - known)
        if unknown:
            msg = (f"unknown style parameter(s) {', '.join(unknown)}; "
                   f"known: {', '.join(sorted(known))}")
            raise RomapError(msg)
        return replace(self, **changes)  # type: ignore[arg-type]


STYLES: dict[str, Style] = {
    "office": Style(
        name="office",
        description="narrow office corridor, single doors in shallow recesses, often in pairs, "
        "little clutter (like the paper's maps a and u)",
    ),
    "university": Style(
        name="university",
        description="wide corridor with many wide double doors in deep recesses, open doors and "
        "crossing corridors (like the paper's hardest building)",
        hallway_width=(2.0, 2.4),
        hallway_length=(30.0, 50.0),
        door_width=(0.85, 0.95),
        double_door_width=(1.6, 2.0),
        double_share=0.5,
        recess_depth=(0.08, 0.15),
        double_recess_depth=(0.3, 0.6),
        wall_between_doors=(1.5, 5.0),
        pair_share=0.1,
        open_share=0.25,
        crossings_per_10m=0.15,
        clutter_per_10m=0.5,
        clutter_mix={"box": 0.2, "bin": 0.3, "furniture": 0.2, "person": 0.3},
    ),
    "lab": Style(
        name="lab",
        description="laboratory corridor cluttered with boxes, bins and furniture along the "
        "walls, doors flush or slightly recessed, some open (like the paper's maps l and n)",
        hallway_width=(1.7, 2.4),
        hallway_length=(20.0, 45.0),
        door_width=(0.80, 0.95),
        double_door_width=(1.25, 1.40),
        double_share=0.1,
        recess_depth=(0.0, 0.17),
        double_recess_depth=(0.05, 0.17),
        wall_between_doors=(1.0, 6.0),
        pair_share=0.15,
        open_share=0.3,
        crossings_per_10m=0.15,
        clutter_per_10m=3.0,
        clutter_mix={"box": 0.35, "bin": 0.15, "furniture": 0.35, "person": 0.15},
    ),
    "building": Style(
        name="building",
        description="a whole floor: corridors at T and L junctions (one 5-6 m wide, one with a "
        "bend), rooms behind open and closed doors, a hall with clutter",
        door_width=(0.80, 0.95),
        recess_depth=(0.05, 0.15),
        layout="building",
    ),
}


def get_style(name: str) -> Style:
    """The style called ``name``; an unknown name raises :class:`RomapError` listing them."""
    try:
        return STYLES[name]
    except KeyError:
        msg = f"unknown style {name!r}, expected one of {', '.join(sorted(STYLES))}"
        raise RomapError(msg) from None
