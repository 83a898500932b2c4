"""Pose IK for the KUKA LWR: reach a pose made from a known state, from the YAML config.

    python python/examples/ik.py
"""

from pathlib import Path

import numpy as np

import oxotica

ROOT = Path(__file__).resolve().parents[2]

robot = oxotica.Robot.from_urdf(str(ROOT / "configs/robots/kuka_lwr.urdf"))
problem = oxotica.Problem.from_yaml(str(ROOT / "configs/problems/lwr_reach.yaml"))

target = robot.pose("lwr_grasp_frame", [0.1, 0.5, -0.2, -1.0, 0.3, 0.7, 0.2])
problem.set_goal("reach", target)
result = problem.solve()
print(result)
error = np.abs(robot.pose("lwr_grasp_frame", result.x) - target).max()
print(f"x = {np.round(result.x, 4)}, max pose error {error:.1e}")
assert result.success and error < 1e-5
