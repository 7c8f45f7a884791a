"""Loop-closure verification: the wide search recovers a revisit whose guess is metres off,
also when the coarse pass runs only from the prescreened best starts."""

from __future__ import annotations

import numpy as np
import pytest

from romap.align import geometry
from romap.align.frontend import scan_points
from romap.align.loops import LoopParams, verify
from romap.align.registration import RegistrationParams, prepare
from tests.align.simulated import clean_log

pytest.importorskip("small_gicp")


def _submap(log, centre: int, half: int = 3) -> np.ndarray:
    """Points of scans ``centre - half .. centre + half`` in the frame of scan ``centre``."""
    frame = log.laser_poses[centre]
    return np.concatenate([geometry.transform(geometry.relative(frame, log.laser_poses[k])[0],
                                              scan_points(log, k, 30.0))
                           for k in range(centre - half, centre + half + 1)])


@pytest.mark.parametrize("wide_starts", [8, 3])
def test_wide_search_recovers_a_revisit_a_metre_off(wide_starts: int) -> None:
    log = clean_log()
    registration = RegistrationParams(resolution=0.1)
    target = prepare(_submap(log, 20), registration)
    source = prepare(_submap(log, 23), registration)
    truth = geometry.relative(log.laser_poses[20], log.laser_poses[23])[0]
    # A guess 1.1 m off sideways and 0.8 m along: beyond the coarse pass's reach from there.
    guess = geometry.compose(truth, np.array([0.8, 1.1, np.radians(2.0)]))[0]
    direct = verify(target, source, guess, LoopParams(search_offset=0.0), registration)
    assert direct.fitness < LoopParams().min_fitness  # the guess alone does not get there
    params = LoopParams(wide_starts=wide_starts)
    found = verify(target, source, guess, params, registration)
    assert found.fitness >= params.min_fitness
    np.testing.assert_allclose(found.pose[:2], truth[:2], atol=0.03)
    assert abs(geometry.wrap(found.pose[2] - truth[2])) < np.radians(0.5)
