"""Scan alignment: raw odometry logs to corrected poses (:func:`align_log`), and the
misalignment score of a map against its scans (:func:`misalignment_score`).

Registration (small_gicp) and pose-graph optimisation (gtsam) come with ``romap[slam]``; they
are imported only when a log is aligned, so the score and the rest of romap work without them.
"""

from romap.align.aligner import AlignmentResult, AlignParams, align_log

__all__ = ["AlignParams", "AlignmentResult", "align_log"]
