"""Registration libraries compared on drifted shared logs (the table in docs/alignment.md).

Scans 3-102 of a drifted copy of a corrected log, each registered onto its three predecessors laid
at the corrected poses, the drifted odometry step as the initial guess; errors against the
corrected relative pose. kiss-icp and karto-scanmatcher are not romap dependencies
(``pip install --no-deps kiss-icp karto-scanmatcher``). Usage:

    PYTHONPATH=src python benchmarks/align_candidates.py intel gicp vgicp kiss karto
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

from romap.align import geometry
from romap.align import registration as reg
from romap.align.drift import drift_log
from romap.align.frontend import scan_points
from romap.io.logs import read_log

LOGS = Path(__file__).resolve().parents[1].parent / "shared" / "data" / "radish-logs"
FINE = reg.RegistrationParams(coarse_iterations=0)


def gicp(target: np.ndarray, source: np.ndarray, guess: np.ndarray) -> np.ndarray:
    return reg.register(reg.prepare(target, FINE), reg.prepare(source, FINE), guess, FINE).pose


def vgicp(target: np.ndarray, source: np.ndarray, guess: np.ndarray) -> np.ndarray:
    import small_gicp  # noqa: PLC0415

    voxels = small_gicp.GaussianVoxelMap(0.3)
    voxels.insert(reg.prepare(target, FINE).cloud)
    result = small_gicp.align(voxels, reg.prepare(source, FINE).cloud,
                              init_T_target_source=geometry.to_matrix(guess),
                              max_correspondence_distance=1.0)
    return geometry.from_matrix(result.T_target_source)


def kiss(target: np.ndarray, source: np.ndarray, guess: np.ndarray) -> np.ndarray:
    from kiss_icp.pybind import kiss_icp_pybind as kp  # noqa: PLC0415

    def cloud(points: np.ndarray) -> object:
        return kp._Vector3dVector(np.column_stack([points, np.zeros(len(points))]))

    voxels = kp._VoxelHashMap(voxel_size=0.1, max_distance=100.0, max_points_per_voxel=20)
    voxels._add_points(cloud(target))
    registration = kp._Registration(max_num_iterations=500, convergence_criterion=1e-4,
                                    max_num_threads=1)
    matrix = registration._align_points_to_map(
        points=cloud(source), voxel_map=voxels, initial_guess=geometry.to_matrix(guess),
        max_correspondance_distance=0.5, kernel=0.1)
    return geometry.from_matrix(np.asarray(matrix))


def karto(log: object, k: int, guess_world: np.ndarray, reference: np.ndarray) -> np.ndarray:
    import karto_scanmatcher as ks  # noqa: PLC0415

    first = log.scan_angles(0)
    start, step = float(first[0]), float(first[1] - first[0])
    config = ks.LaserScanConfig(start, start + step * (len(first) - 1), step, 0.1,
                                30.0, 30.0, "laser")

    def scan(i: int, pose: np.ndarray) -> object:
        p = ks.Pose2(*pose)
        return ks.LocalizedRangeScan(config, np.nan_to_num(log.scan_ranges(i), nan=30.0).tolist(),
                                     p, p, i, float(log.times[i]))

    matcher = ks.Wrapper(ks.ScanMatcherConfig())
    best = matcher.match_scan(scan(k, guess_world),
                              [scan(j, reference[j]) for j in range(k - 3, k)], True, True)
    return np.array([best.best_pose.x, best.best_pose.y, best.best_pose.yaw])


def main() -> None:
    name, libraries = sys.argv[1], sys.argv[2:]
    truth = read_log(LOGS / "corrected" / f"{name}-corrected.log.gz")
    drifted = drift_log(truth)
    scans = [scan_points(drifted, i, 30.0) for i in range(len(drifted))]
    for library in libraries:
        errors, start = [], time.perf_counter()
        for k in range(3, 103):
            frame = truth.laser_poses[k - 1]
            exact = geometry.relative(frame, truth.laser_poses[k])[0]
            step = geometry.relative(drifted.laser_poses[k - 1], drifted.laser_poses[k])[0]
            guess_world = geometry.compose(frame, step)[0]
            if library == "karto":
                found = geometry.relative(frame, karto(drifted, k, guess_world,
                                                       truth.laser_poses))[0]
            else:
                target = np.concatenate([
                    geometry.transform(geometry.relative(frame, truth.laser_poses[j])[0],
                                       scans[j]) for j in range(k - 3, k)])
                method = {"gicp": gicp, "vgicp": vgicp, "kiss": kiss}[library]
                found = method(target, scans[k], step)
            e = found - exact
            errors.append([np.hypot(e[0], e[1]), abs(float(geometry.wrap(e[2])))])
        err = np.array(errors)
        ms = (time.perf_counter() - start) / len(err) * 1000
        print(f"| {name} | {library} | {np.median(err[:, 0]) * 100:.1f} | "
              f"{np.percentile(err[:, 0], 90) * 100:.1f} | {np.degrees(np.median(err[:, 1])):.2f} "
              f"| {ms:.0f} |", flush=True)


if __name__ == "__main__":
    main()
