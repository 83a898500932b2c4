"""The cost of the Python boundary, measured beside the same work in Rust in one run.

    python python/bench/boundary.py [--json]

* solve: wall time of `Problem.solve()` from Python minus the solver's own set-up and solve
  time (what Rust measured inside the same call): the boundary's overhead per solve;
* evaluate: `Problem.evaluate(x)` (phi and J of the LWR reach) per call;
* FK+J: `Robot.pose_and_jacobian` of one frame per call, and per state in a batch of 1000;
* solve_many: solves per second on 1 thread and on every core.

Medians over repetitions (the machines here are shared and noisy).
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import time
import timeit
from pathlib import Path

import numpy as np

import oxotica

ROOT = Path(__file__).resolve().parents[2]


def per_call(stmt: str, names: dict, calls: int, reps: int) -> float:
    """Median over `reps` batches of the seconds per call of `stmt` (timeit: no wrapper call
    is timed with it)."""
    return statistics.median(t / calls for t in timeit.repeat(stmt, globals=names, number=calls, repeat=reps))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--json", action="store_true")
    parser.add_argument("--reps", type=int, default=15)
    args = parser.parse_args()

    robot = oxotica.Robot.from_urdf(str(ROOT / "configs/robots/kuka_lwr.urdf"))
    problem = oxotica.Problem.from_yaml(str(ROOT / "configs/problems/lwr_reach.yaml"))
    q = robot.random_states(1, seed=3)[0]

    # Solve: the same start and goal every call, so every call does the same Rust work.
    overheads, rust = [], []
    for _ in range(args.reps):
        batch_wall, batch_rust = 0.0, 0.0
        for _ in range(200):
            start = time.perf_counter()
            result = problem.solve()
            batch_wall += time.perf_counter() - start
            batch_rust += result.setup_time + result.solve_time
        overheads.append((batch_wall - batch_rust) / 200)
        rust.append(batch_rust / 200)
    solve_overhead, solve_rust = statistics.median(overheads), statistics.median(rust)

    names = {"problem": problem, "robot": robot, "q": q, "x": problem.start, "qs": robot.random_states(1000, seed=4)}
    evaluate = per_call("problem.evaluate(x)", names, 2000, args.reps)
    fk_j = per_call("robot.pose_and_jacobian('lwr_flange', q)", names, 5000, args.reps)
    names.update(P=np.empty((4, 4)), J=np.empty((6, robot.dof)))
    fk_j_into = per_call("robot.pose_and_jacobian_into('lwr_flange', q, P, J)", names, 5000, args.reps)
    fk_j_batch = per_call("robot.jacobians('lwr_flange', qs)", names, 5, args.reps) / 1000
    pose_batch = per_call("robot.poses('lwr_flange', qs)", names, 5, args.reps) / 1000

    # Reachable pose targets (the grasp frame at random states), as in `oxotica bench ik`.
    goals = [{"reach": robot.pose("lwr_grasp_frame", s)} for s in robot.random_states(2000, seed=6)]
    cores = os.cpu_count() or 1
    rates = {}
    for threads in sorted({1, cores}):
        names.update(goals=goals, threads=threads)
        wall = per_call("problem.solve_many(goals, threads=threads)", names, 1, max(5, args.reps // 3))
        rates[threads] = len(goals) / wall

    report = {
        "solve_rust_us": solve_rust * 1e6,
        "solve_python_overhead_us": solve_overhead * 1e6,
        "evaluate_us": evaluate * 1e6,
        "fk_jacobian_us": fk_j * 1e6,
        "fk_jacobian_into_us": fk_j_into * 1e6,
        "fk_jacobian_batch_us_per_state": fk_j_batch * 1e6,
        "pose_batch_us_per_state": pose_batch * 1e6,
        "solve_many_per_s": {str(k): v for k, v in rates.items()},
        "solve_many_speedup": rates[max(rates)] / rates[1],
        "cores": cores,
    }
    if args.json:
        json.dump(report, sys.stdout, indent=2)
        print()
        return
    print(f"solve: Rust {report['solve_rust_us']:.1f} us, Python boundary +{report['solve_python_overhead_us']:.2f} us per solve")
    print(f"evaluate (phi, J): {report['evaluate_us']:.2f} us per call")
    print(f"FK+J one frame: {report['fk_jacobian_us']:.2f} us per call, into the caller's arrays {report['fk_jacobian_into_us']:.2f} us, batch {report['fk_jacobian_batch_us_per_state']:.2f} us per state (poses only {report['pose_batch_us_per_state']:.2f})")
    print("solve_many: " + ", ".join(f"{k} thread(s) {v:.0f} solves/s" for k, v in rates.items()) + f", speed-up {report['solve_many_speedup']:.2f}x on {cores} cores")


if __name__ == "__main__":
    main()
