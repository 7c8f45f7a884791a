"""Metropolis moves that relabel many segments at once: a side's whole Wall set, a wall run.

Single-site Gibbs cannot leave a labelling in which a side's Wall object is built from the
wrong pieces when the better labelling gives the side a different Wall set (or none): changing
one piece alone moves the Wall line through a worse state than either end, so chains stay where
they started and the marginals depend on the seed. Three moves, each leaving ``p(y | x)``
invariant (Metropolis-Hastings, ``E = w · f``: numba's :class:`~.kernel_energy.KernelEnergy`
for the built-in templates, microseconds a proposal, else :meth:`RomapModel.energy`):

* **clear / restore a side** (any Wall-object group: a side, a run, a room's wall line;
  :meth:`BlockMover.side_move`): with probability 1/2 *clear*: if the side has Walls, all
  become Other; otherwise nothing. With probability 1/2 *restore*: if the side has no Wall,
  each of its Others becomes Wall independently with probability ``π_k``
  (:func:`restore_probabilities`: the model's own local classifier, W against O, clipped to
  [0.05, 0.95]); otherwise nothing. A clear from ``y`` and the restore that gives ``y`` back are
  each other's reverse, so the acceptance is ``min(1, exp(E' - E) q(y | y') / q(y' | y))`` with
  ``q`` the product of the ``π_k`` (or ``1 - π_k``) of the side's Others.
* **swap a Wall and an Other of a side** (:meth:`BlockMover.swap_move`): one uniformly chosen
  Wall and one uniformly chosen Other exchange labels (a symmetric proposal: the counts stay),
  accepted with ``min(1, exp(E' - E))``; it changes which pieces make a side's Wall without
  emptying the side.
* **relabel a wall run** (:meth:`BlockMover.run_move`): groups depending on geometry only
  (:func:`wall_run_groups`: in each group, the segments at least :data:`MIN_LENGTH` long within
  :data:`MAX_ANGLE_DEG` of the group's wall, clustered by depth with gaps over :data:`DEPTH_GAP`); a
  group whose segments share one label gets one of the two other labels for all (a symmetric
  proposal), accepted with ``min(1, exp(E' - E))``; groups with mixed labels are left alone.
* **relabel a cluster of equal neighbours** (:mod:`.cluster_moves`): a connected component of
  equally labelled neighbours gets another label at once; :data:`CLUSTER_TRIES_PER` segments
  per proposal (at least one proposal per pass).
"""

from __future__ import annotations

import math

import numpy as np

from romap.errors import RomapError
from romap.inference.cluster_moves import cluster_move
from romap.inference.starts import local_scores
from romap.labels import N_LABELS, Label
from romap.model.instance import HallwayInstance
from romap.model.model import RomapModel
from romap.model.view import LabelView
from romap.model.walls import line_from_moments

#: Shortest segment in a wall-run group (metres).
MIN_LENGTH = 1.0
#: Largest angle to the hallway axis of a grouped segment (degrees).
MAX_ANGLE_DEG = 15.0
#: Depth gap (metres, across the axis) that separates two wall runs of a side.
DEPTH_GAP = 0.15
#: Bounds of a restore probability (every labelling stays reachable both ways).
PI_MIN, PI_MAX = 0.05, 0.95
_W, _O = int(Label.WALL), int(Label.OTHER)
#: One cluster proposal per this many segments of a unit, per pass.
CLUSTER_TRIES_PER = 10
#: Which moves a pass makes: every move, or the cluster moves only.
BLOCK_MOVES = ("all", "cluster")


def wall_run_groups(inst: HallwayInstance) -> list[np.ndarray]:
    """Clusters (sorted arrays, two or more segments) of long pieces parallel to their
    Wall-object group's wall (a hallway side, a room's wall line: :func:`group_normal`), by
    depth along its normal."""
    sin_max = math.sin(math.radians(MAX_ANGLE_DEG))
    mid = 0.5 * (inst.a + inst.b)
    groups = []
    for g in range(inst.n_groups):
        members = inst.members(g)
        normal = group_normal(inst, members)
        parallel = np.abs(inst.dirs[members] @ normal) <= sin_max
        members = members[(inst.lengths[members] >= MIN_LENGTH) & parallel]
        depth = mid[members] @ normal
        order = np.argsort(depth, kind="stable")
        members, depth = members[order], depth[order]
        breaks = np.flatnonzero(np.diff(depth) > DEPTH_GAP) + 1
        groups.extend(np.sort(c) for c in np.split(members, breaks) if len(c) >= 2)
    return groups


def group_normal(inst: HallwayInstance, members: np.ndarray) -> np.ndarray:
    """Unit normal of the total-least-squares line through all of a group's segments (labels
    ignored): the direction of its wall, whatever the unit's frame."""
    m = inst.moments[members].sum(axis=0)
    nx, ny, _ = line_from_moments(*m, 0.0, 1.0)
    return np.array([nx, ny])


def restore_probabilities(model: RomapModel, inst: HallwayInstance) -> np.ndarray:
    """(n,) ``π_k``: the local classifier's ``p(W) / (p(W) + p(O))``, clipped."""
    scores = local_scores(model, inst)
    pi = 1.0 / (1.0 + np.exp(np.clip(scores[:, _O] - scores[:, _W], -50, 50)))
    return np.clip(pi, PI_MIN, PI_MAX)


class BlockMover:
    """Block moves of one hallway; counts of tried and accepted moves."""

    def __init__(self, model: RomapModel, inst: HallwayInstance, moves: str = "all") -> None:
        if moves not in BLOCK_MOVES:
            msg = f"unknown block moves {moves!r}, expected one of {', '.join(BLOCK_MOVES)}"
            raise RomapError(msg)
        self.model, self.inst = model, inst
        walls = moves == "all"  # the side, swap and wall-run moves
        self.groups = wall_run_groups(inst) if walls else []
        self.sides = [m for g in range(inst.n_groups) if walls and len(m := inst.members(g))]
        self.pi = restore_probabilities(model, inst)
        self.tried = self.accepted = 0
        self._energy = None
        if model.kernel_supported and self.active:
            from romap.inference.kernel_energy import KernelEnergy  # noqa: PLC0415 (numba)

            self._energy = KernelEnergy(model, inst)

    @property
    def active(self) -> bool:
        """Whether there is anything to move."""
        return bool(self.groups or self.sides or len(self.inst.pairs))

    def energy(self, labels: np.ndarray) -> float:
        """``w · f`` of the hallway under ``labels``."""
        if self._energy is not None:
            return self._energy(labels)
        return self.model.energy(LabelView.create(self.inst, labels))

    def _accept(self, labels: np.ndarray, proposal: np.ndarray, energy: float,
                log_q_ratio: float, u: float) -> float:
        e_new = self.energy(proposal)
        self.tried += 1
        log_alpha = e_new - energy + log_q_ratio
        if log_alpha >= 0 or u < math.exp(log_alpha):
            labels[:] = proposal
            self.accepted += 1
            return e_new
        return energy

    def side_move(self, labels: np.ndarray, members: np.ndarray, energy: float,
                  rng: np.random.Generator) -> float:
        """Clear or restore one side (see the module docstring); returns the new energy."""
        clear, u = rng.random() < 0.5, rng.random()
        walls = members[labels[members] == _W]
        proposal = labels.copy()
        if clear:
            if len(walls) == 0:
                return energy
            proposal[walls] = _O
            others = members[proposal[members] == _O]  # the restore would start from these
            chosen = np.isin(others, walls)
        else:
            if len(walls):
                return energy
            others = members[labels[members] == _O]
            chosen = rng.random(len(others)) < self.pi[others]
            if not chosen.any():
                return energy
            proposal[others[chosen]] = _W
        pi = self.pi[others]
        log_q = float(np.sum(np.where(chosen, np.log(pi), np.log1p(-pi))))
        # clear: q(back) = restore of exactly these; restore: q(back) = 1, q(forward) = log_q
        return self._accept(labels, proposal, energy, log_q if clear else -log_q, u)

    def run_move(self, labels: np.ndarray, group: np.ndarray, energy: float,
                 rng: np.random.Generator) -> float:
        """Relabel a uniformly labelled wall run (see the module docstring)."""
        pick, u = rng.random(), rng.random()
        current = int(labels[group[0]])
        if np.any(labels[group] != current):
            return energy
        proposal = labels.copy()
        proposal[group] = (current + 1 + int(pick * (N_LABELS - 1))) % N_LABELS
        return self._accept(labels, proposal, energy, 0.0, u)

    def swap_move(self, labels: np.ndarray, members: np.ndarray, energy: float,
                  rng: np.random.Generator) -> float:
        """Swap the labels of one Wall and one Other of a side, both uniformly chosen: the same
        counts of Walls and Others before and after, so the proposal is symmetric. It moves
        between two Wall sets of a side ("this long piece is the Wall" against "that one")
        without passing through the worse states in between, or through an empty side."""
        walls = members[labels[members] == _W]
        others = members[labels[members] == _O]
        i, j, u = rng.random(), rng.random(), rng.random()
        if len(walls) == 0 or len(others) == 0:
            return energy
        proposal = labels.copy()
        proposal[walls[int(i * len(walls))]] = _O
        proposal[others[int(j * len(others))]] = _W
        return self._accept(labels, proposal, energy, 0.0, u)

    def sweep(self, labels: np.ndarray, energy: float, rng: np.random.Generator) -> float:
        """One side move and one swap move per side, one run move per group, cluster moves
        (:data:`CLUSTER_TRIES_PER`); ``labels``
        updated in place. ``energy`` is that of the given labels; returns that of the final
        ones."""
        for members in self.sides:
            energy = self.side_move(labels, members, energy, rng)
            energy = self.swap_move(labels, members, energy, rng)
        for group in self.groups:
            energy = self.run_move(labels, group, energy, rng)
        if len(self.inst.pairs):
            for _ in range(max(1, self.inst.n // CLUSTER_TRIES_PER)):
                energy, accepted = cluster_move(self.inst, self.energy, labels, energy, rng)
                self.tried += 1
                self.accepted += int(accepted)
        return energy
