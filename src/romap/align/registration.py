"""Scan registration: the planar rigid motion that lays one 2-D point set onto another, by
small_gicp's GICP (:func:`register`), with a fitness test on the result.

small_gicp registers 3-D clouds. A 2-D scan in the plane z = 0 gives degenerate covariances (no
spread in z nor across a wall), so each point is extruded into ``layers`` copies at heights
``h - r .. h + r`` (``r`` the downsampling resolution): a wall becomes a vertical plane, whose GICP
covariance is flat across the wall, as in a 3-D scan. The 3-D result is projected back onto the
ground plane (z, roll and pitch dropped).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from romap.align import geometry
from romap.align._backend import require


@dataclass(frozen=True)
class RegistrationParams:
    """Registration settings (metres unless stated).

    Attributes:
        resolution: voxel size of the downsampling, also the spacing of the extruded layers.
        neighbours: points used to estimate each point's covariance.
        coarse_distance: largest point-pair distance of the first (coarse) pass...
        coarse_iterations: ...and its iterations (it need not converge, only come near; 0
            skips the pass, for good initial guesses).
        fine_distance: largest point-pair distance of the second (fine) pass.
        max_iterations: Gauss-Newton iterations per pass.
        inlier_distance: a source point within this of the target counts for the fitness.
        layers: copies of each point at heights ``-resolution .. +resolution`` (odd, >= 3)...
        height: ...around this height (inside one voxel row of a voxel map of cells up to
            twice this size).
    """

    resolution: float = 0.05
    neighbours: int = 10
    coarse_distance: float = 1.0
    coarse_iterations: int = 8
    fine_distance: float = 0.25
    max_iterations: int = 30
    inlier_distance: float = 0.1
    layers: int = 3
    height: float = 0.15


@dataclass(frozen=True)
class Cloud:
    """A point set ready for registration: 2-D points, the extruded 3-D cloud and its search
    tree, and the height of the cloud's middle layer (the 2-D points themselves, so that the
    tree's nearest neighbour of a point at that height is its nearest 2-D neighbour)."""

    points: np.ndarray
    cloud: object
    cloud_tree: object
    height: float = 0.0

    def __len__(self) -> int:
        return len(self.points)


@dataclass(frozen=True)
class Registration:
    """The result of :func:`register`: ``pose`` of the source frame in the target frame.

    ``fitness`` is the share of (downsampled) source points within ``inlier_distance`` of a
    target point, ``rmse`` their root mean square distance (metres), ``converged`` small_gicp's
    own flag of the fine pass. ``information`` is the (3, 3) Gauss-Newton Hessian of the fine
    pass for the planar motion ``(x, y, theta)`` in the source frame (zeros when not
    registered): large where the scene pins the motion down, small along a corridor.
    """

    pose: np.ndarray
    fitness: float
    rmse: float
    converged: bool
    information: np.ndarray = field(default_factory=lambda: np.zeros((3, 3)))


def _heights(params: RegistrationParams) -> np.ndarray:
    """Heights of the extruded layers (odd count: the middle one is ``params.height``)."""
    return params.height + params.resolution * np.linspace(-1.0, 1.0, max(3, params.layers | 1))


def _extrude(points: np.ndarray, params: RegistrationParams) -> np.ndarray:
    heights = _heights(params)
    xy = np.repeat(points, len(heights), axis=0)
    z = np.tile(heights, len(points))
    return np.column_stack([xy, z])


def prepare(points: np.ndarray, params: RegistrationParams | None = None) -> Cloud:
    """A :class:`Cloud` of (K, 2) points: 2-D downsampling, extrusion, covariances, trees."""
    sg = require("small_gicp")
    p = params or RegistrationParams()
    pts = np.asarray(points, dtype=float).reshape(-1, 2)
    pts = pts[np.all(np.isfinite(pts), axis=1)]
    if len(pts):
        flat = sg.voxelgrid_sampling(np.column_stack([pts, np.zeros(len(pts))]), p.resolution)
        pts = np.asarray(flat.points())[:, :2].copy()
    cloud = sg.PointCloud(_extrude(pts, p))
    cloud_tree = sg.KdTree(cloud)
    if len(pts):
        sg.estimate_covariances(cloud, cloud_tree, num_neighbors=p.neighbours)
    heights = _heights(p)
    return Cloud(pts, cloud, cloud_tree, float(heights[len(heights) // 2]))


def fitness(target: Cloud, source: Cloud, pose: np.ndarray,
            inlier_distance: float) -> tuple[float, float]:
    """``(share of inliers, rmse of inliers)`` of ``source`` laid at ``pose`` onto ``target``."""
    if len(source) == 0 or len(target) == 0:
        return 0.0, float("inf")
    laid = geometry.transform(pose, source.points)
    query = np.column_stack([laid, np.full(len(laid), target.height)])
    _, squared = target.cloud_tree.batch_nearest_neighbor_search(query)
    d = np.sqrt(np.asarray(squared, dtype=float))
    inlier = d <= inlier_distance
    if not inlier.any():
        return 0.0, float("inf")
    return float(inlier.mean()), float(np.sqrt(np.mean(d[inlier] ** 2)))


def register(target: Cloud, source: Cloud, guess: np.ndarray,
             params: RegistrationParams | None = None) -> Registration:
    """Register ``source`` onto ``target`` starting from the planar pose ``guess`` (coarse then
    fine GICP pass); a point set too small to register gives fitness 0 and the guess back."""
    sg = require("small_gicp")
    p = params or RegistrationParams()
    guess = np.asarray(guess, dtype=float).reshape(3)
    if len(source) < p.neighbours or len(target) < p.neighbours:
        return Registration(guess, 0.0, float("inf"), False)
    matrix = geometry.to_matrix(guess)
    converged, hessian = False, np.zeros((6, 6))
    passes = ((p.coarse_distance, p.coarse_iterations), (p.fine_distance, p.max_iterations))
    for distance, iterations in passes:
        if iterations <= 0:
            continue
        result = sg.align(target.cloud, source.cloud, target.cloud_tree,
                          init_T_target_source=matrix, registration_type="GICP",
                          max_correspondence_distance=distance, max_iterations=iterations)
        matrix, converged = result.T_target_source, bool(result.converged)
        hessian = np.asarray(result.H, dtype=float)
    pose = geometry.from_matrix(matrix)
    if not np.all(np.isfinite(pose)) or not np.all(np.isfinite(hessian)):
        return Registration(guess, 0.0, float("inf"), False)
    share, rmse = fitness(target, source, pose, p.inlier_distance)
    return Registration(pose, share, rmse, converged, planar_information(hessian))


def planar_information(hessian: np.ndarray) -> np.ndarray:
    """The (x, y, theta) block of small_gicp's 6x6 Hessian (ordered rx, ry, rz, tx, ty, tz,
    right perturbation: the source frame), the other motions held fixed."""
    order = [3, 4, 2]
    return np.asarray(hessian, dtype=float)[np.ix_(order, order)]


def step_covariance(information: np.ndarray, min_sigma: float) -> np.ndarray | None:
    """(3, 3) covariance of a registration from its ``information``, scaled so that its best
    determined translation has standard deviation ``min_sigma``.

    GICP's Hessian counts every (extruded, downsampled, mutually correlated) point as an
    independent measurement, so its scale is not a calibrated precision, but its shape is:
    the ratio between directions says which the scene pins down. None when the Hessian is not
    positive definite (nothing registered)."""
    info = 0.5 * (information + information.T)
    eigen = np.linalg.eigvalsh(info)
    if not np.all(np.isfinite(info)) or eigen[0] <= 1e-12 * max(eigen[-1], 1e-300):
        return None
    covariance = np.linalg.inv(info)
    best = float(np.linalg.eigvalsh(covariance[:2, :2])[0])
    return covariance * (min_sigma ** 2 / best)
