"""oxotica against pink's differential IK, in one process, on the same 200 random reachable
pose targets of the KUKA LWR (the grasp frame's pose at uniformly random states within the
limits), from the same start state:

    pip install pin-pink "qpsolvers[quadprog]"     # not dependencies of oxotica
    python python/bench/pink_ik.py [--targets 200] [--json]

Success for both: position error below 1e-4 m and orientation error below 1e-3 rad. oxotica
solves `configs/problems/lwr_reach.yaml` (Levenberg-Marquardt with its restarts); pink
integrates its QP velocity (quadprog, `dt` 0.1, joint limits as pink's configuration limits) until
the errors are met, 500 steps, or a QP without a solution (a failure; with DAQP instead of
quadprog about a third of the targets end that way, at a limit). Times are wall-clock per target from Python, medians.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from pathlib import Path

import numpy as np

import oxotica

ROOT = Path(__file__).resolve().parents[2]
URDF = ROOT / "configs/robots/kuka_lwr.urdf"
FRAME = "lwr_grasp_frame"
START = np.array([0.0, 0.3, 0.0, -1.2, 0.0, 0.6, 0.0])


def pose_error(a: np.ndarray, b: np.ndarray) -> tuple[float, float]:
    """Position error (m) and rotation angle between two 4x4 poses (rad)."""
    r = a[:3, :3].T @ b[:3, :3]
    angle = float(np.arccos(np.clip((np.trace(r) - 1) / 2, -1.0, 1.0)))
    return float(np.linalg.norm(a[:3, 3] - b[:3, 3])), angle


def succeeded(robot: oxotica.Robot, q: np.ndarray, target: np.ndarray) -> bool:
    position, angle = pose_error(robot.pose(FRAME, q), target)
    return position < 1e-4 and angle < 1e-3


def run_oxotica(robot, targets):
    problem = oxotica.Problem.from_yaml(str(ROOT / "configs/problems/lwr_reach.yaml"))
    times, wins = [], 0
    for target in targets:
        start = time.perf_counter()
        problem.set_goal("reach", target)
        result = problem.solve(x0=START)
        times.append(time.perf_counter() - start)
        wins += succeeded(robot, result.x, target)
    return wins / len(targets), statistics.median(times)


def run_pink(robot, targets):
    import pinocchio as pin
    import pink
    import pink.exceptions
    from pink.tasks import FrameTask

    # Pinocchio's URDF parser (pin 3.8's urdfdom) refuses the version="1.1" our LWR declares
    # for its capsules, and the capsules: pink needs only the kinematics, so the file is read
    # as URDF 1.0 with the collision capsules as cylinders.
    text = URDF.read_text().replace("<capsule ", "<cylinder ").replace('version="1.1"', 'version="1.0"')
    model = pin.buildModelFromXML(text)
    data = model.createData()
    times, wins = [], 0
    for target in targets:
        start = time.perf_counter()
        configuration = pink.Configuration(model, data, START.copy())
        task = FrameTask(FRAME, position_cost=1.0, orientation_cost=1.0)
        task.set_target(pin.SE3(target[:3, :3], target[:3, 3]))
        for _ in range(500):
            error = task.compute_error(configuration)
            if np.linalg.norm(error[:3]) < 1e-4 and np.linalg.norm(error[3:]) < 1e-3:
                break
            try:
                velocity = pink.solve_ik(configuration, [task], 0.1, solver="quadprog")
            except pink.exceptions.NoSolutionFound:
                break  # a QP with no solution (the state at a limit): this target fails
            configuration.integrate_inplace(velocity, 0.1)
        times.append(time.perf_counter() - start)
        wins += succeeded(robot, configuration.q, target)
    return wins / len(targets), statistics.median(times)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--targets", type=int, default=200)
    parser.add_argument("--seed", type=int, default=3)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    try:
        import pink  # noqa: F401
    except ImportError:
        sys.exit("pink is not installed: pip install pin-pink 'qpsolvers[quadprog]'")
    robot = oxotica.Robot.from_urdf(str(URDF))
    targets = [robot.pose(FRAME, q) for q in robot.random_states(args.targets, seed=args.seed)]
    ox_success, ox_time = run_oxotica(robot, targets)
    pink_success, pink_time = run_pink(robot, targets)
    report = {
        "targets": args.targets,
        "oxotica": {"success": ox_success, "median_s": ox_time},
        "pink": {"success": pink_success, "median_s": pink_time},
        "speedup": pink_time / ox_time,
    }
    if args.json:
        json.dump(report, sys.stdout, indent=2)
        print()
        return
    print(f"{args.targets} targets: oxotica {100 * ox_success:.1f}% in {ox_time * 1e6:.0f} us (median), "
          f"pink {100 * pink_success:.1f}% in {pink_time * 1e3:.2f} ms; oxotica {report['speedup']:.0f}x faster")


if __name__ == "__main__":
    main()
