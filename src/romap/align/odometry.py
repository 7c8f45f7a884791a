"""How far wheel odometry is trusted between two scans, and the fusion of a registration with
it: along a corridor a scan registration slides, and the odometry step says how far it went."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from romap.align import geometry


@dataclass(frozen=True)
class OdometryNoise:
    """Standard deviation of an odometry step (metres, radians): a deliberately loose model, the
    same for every log, so that odometry decides only the directions a scan registration cannot
    (along a featureless corridor) and never pulls a well-registered step towards its own
    systematic error (a scale or heading bias does not average out): 20% of the distance,
    3 degrees per metre and 10% of the turn.

    Attributes:
        per_metre: translation error per metre of the step...
        translation_floor: ...plus this, in x and y.
        heading_per_radian: heading error per radian turned...
        heading_per_metre: ...plus this per metre driven...
        heading_floor: ...plus this.
    """

    per_metre: float = 0.2
    translation_floor: float = 0.01
    heading_per_radian: float = 0.1
    heading_per_metre: float = 0.05
    heading_floor: float = 0.005

    def covariance(self, step: np.ndarray) -> np.ndarray:
        """(3, 3) diagonal covariance of the odometry step ``(dx, dy, dtheta)``."""
        dx, dy, dth = np.asarray(step, dtype=float).reshape(3)
        length = float(np.hypot(dx, dy))
        translation = self.per_metre * length + self.translation_floor
        heading = (self.heading_per_radian * abs(geometry.wrap(dth)) + self.heading_per_metre
                   * length + self.heading_floor)
        return np.diag([translation ** 2, translation ** 2, heading ** 2])


def fuse(guess: np.ndarray, odometry_covariance: np.ndarray, registered: np.ndarray,
         registration_covariance: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The pose that best agrees with the odometry ``guess`` and the ``registered`` pose (both
    laser poses; covariances in the scan's own frame), and its covariance.

    One Gauss-Newton step in the frame of the guess: exact for the small corrections a
    registration makes to its initial guess."""
    info_odometry = np.linalg.inv(odometry_covariance)
    info_registration = np.linalg.inv(registration_covariance)
    covariance = np.linalg.inv(info_odometry + info_registration)
    correction = geometry.relative(guess, registered)[0]
    fused = covariance @ (info_registration @ correction)
    return geometry.compose(guess, fused)[0], 0.5 * (covariance + covariance.T)
