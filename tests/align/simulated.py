"""Simulated logs with exact truth for the alignment tests (no pose noise: the log's poses are
the truth)."""

from __future__ import annotations

from functools import cache

from romap.scan_log import ScanLog
from romap.sim import Scanner, generate_world, simulate_scans


@cache
def clean_log(spacing: float = 0.5) -> ScanLog:
    """A simulated office log whose poses are exact (ranges have 1 cm noise)."""
    world = generate_world("office", seed=3)
    scanner = Scanner(scan_spacing=spacing, pose_sigma=0.0, heading_sigma_deg=0.0,
                      max_range=30.0)
    return simulate_scans(world, scanner, seed=3).log
