"""Distance and angle to the Wall object, with a uniform baseline for a group without Walls.

Under :class:`~romap.model.templates_wall.WallRelation` a Door or Other whose Wall-object group
has no Wall segment scores 0 for its distance and angle terms, while under a Wall line it scores
the log-probability of its histogram bins, always negative. So emptying a group of its Walls
*removes* a negative term from every Door and Other of the group: the model rewards "this side
has no Wall" for no reason in the data, and real logs showed near-tied modes ("the long pieces
are this side's Wall" against "no Wall, all Other", within a few nats) that made labels and
marginals depend on the seed (docs/evaluation.md, issue 11).

:class:`WallRelationUniform` (``wall_relation_u``) scores such a segment as if its distance and
angle carried no information: the log-probability of one bin under a uniform histogram over
the same range, ``-log(bins)``, with the same learned weights as the bins it replaces. A
segment in no group at all (a room's loose pieces) has no wall to relate to under any
labelling and keeps 0, so nothing pushes it towards Wall.
"""

from __future__ import annotations

import math

import numpy as np

from romap.model.template import register_template
from romap.model.templates_wall import WallRelation
from romap.model.view import LabelView


@register_template
class WallRelationUniform(WallRelation):
    """:class:`WallRelation` whose Doors and Others in an empty group take ``-log(bins)``."""

    name = "wall_relation_u"
    #: read by the numba kernel (:class:`romap.inference.kernel.KernelSweeper`)
    empty_uniform = True

    def uniform_logp(self) -> tuple[float, float]:
        """``(-log distance bins, -log angle bins)``: one bin of a uniform histogram."""
        return -math.log(len(self.distance[0].logp)), -math.log(len(self.angle[0].logp))

    def terms(self, view: LabelView, idx: np.ndarray) -> np.ndarray:
        out = super().terms(view, idx)
        idx = np.asarray(idx, dtype=np.int64)
        empty = (view.inst.group[idx] >= 0) & ~view.geometry(idx).has
        ud, ua = self.uniform_logp()
        for j, lab in enumerate(self.labels):
            mask = empty & (view.labels[idx] == lab)
            out[mask, 2 * j] = ud
            out[mask, 2 * j + 1] = ua
        return out


__all__ = ["WallRelationUniform"]
