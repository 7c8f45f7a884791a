"""Simulated hallways with ground truth: worlds, a laser simulator, CARMEN output and scoring."""

from romap.sim.carmen_writer import format_carmen, write_carmen
from romap.sim.generate import generate_world
from romap.sim.laser import NO_HIT, Scanner, SimulatedLog, cast_rays, simulate_scans
from romap.sim.styles import STYLES, Style, get_style
from romap.sim.truth import (
    Association,
    assign_truth,
    associate,
    extraction_scores,
    hit_counts,
    labelling_scores,
)
from romap.sim.world import Clutter, Door, SimHallway, Surfaces, Wall, World
from romap.sim.world_io import format_world, parse_world, read_world, write_world

__all__ = [
    "NO_HIT", "STYLES", "Association", "Clutter", "Door", "Scanner", "SimHallway",
    "SimulatedLog", "Style", "Surfaces", "Wall", "World", "assign_truth", "associate",
    "cast_rays", "extraction_scores", "format_carmen", "format_world", "generate_world",
    "get_style", "hit_counts", "labelling_scores", "parse_world", "read_world",
    "simulate_scans", "write_carmen", "write_world",
]
