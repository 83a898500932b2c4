"""A batch of IK solves three ways: one by one, `solve_many` on every core (one process,
the GIL released), and a `multiprocessing.Pool` whose workers receive the pickled problem.

    python python/examples/batch_pool.py
"""

import multiprocessing
import time
from pathlib import Path

import numpy as np

import oxotica

ROOT = Path(__file__).resolve().parents[2]


def solve_one(args):
    problem, goal = args  # the problem arrives pickled: its YAML, goals and weights
    problem.set_goal("reach", goal)
    return problem.solve().x


def main() -> None:
    robot = oxotica.Robot.from_urdf(str(ROOT / "configs/robots/kuka_lwr.urdf"))
    problem = oxotica.Problem.from_yaml(str(ROOT / "configs/problems/lwr_reach.yaml"))
    goals = [robot.pose("lwr_grasp_frame", q) for q in robot.random_states(200, seed=1)]

    start = time.perf_counter()
    for goal in goals:
        problem.set_goal("reach", goal)
        problem.solve()
    one_by_one = time.perf_counter() - start

    start = time.perf_counter()
    results = problem.solve_many([{"reach": goal} for goal in goals])
    many = time.perf_counter() - start

    with multiprocessing.Pool(2) as pool:
        start = time.perf_counter()
        states = pool.map(solve_one, [(problem, goal) for goal in goals])
        pooled = time.perf_counter() - start

    success = sum(r.success for r in results) / len(results)
    print(f"{len(goals)} pose targets: one by one {one_by_one * 1e3:.1f} ms, solve_many {many * 1e3:.1f} ms, "
          f"Pool(2) {pooled * 1e3:.1f} ms; success {100 * success:.1f}%")
    assert len(states) == len(goals) and all(np.all(np.isfinite(s)) for s in states)


if __name__ == "__main__":
    main()
