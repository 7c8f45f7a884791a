"""Which segments to label next: the ranking shared by ``romap suggest`` and ``romap view``."""

from romap.active.suggest import rank_segments, suggest_segments

__all__ = ["rank_segments", "suggest_segments"]
