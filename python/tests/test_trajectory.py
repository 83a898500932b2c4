"""Trajectory: time-indexed problems from YAML, per-step goals and weights, the solved
trajectory as an array, the check between the steps, errors."""

import numpy as np
import pytest

import oxotica


def test_a_smooth_motion_reaches_its_goal_posture(root):
    trajectory = oxotica.Trajectory.from_yaml(str(root / "configs/problems/lwr_smooth_motion.yaml"))
    assert (trajectory.kind, trajectory.steps, trajectory.tau) == ("BoundedTimeIndexed", 50, 0.04)
    assert trajectory.joints[0] == "lwr_a1" and trajectory.solver_name == "LevenbergMarquardt"
    result = trajectory.solve()
    assert result.success, result
    states = result.trajectory
    assert states.shape == (51, 7)
    np.testing.assert_allclose(states[0], [0.0, -0.3, 0.0, 1.2, 0.0, -1.6, 0.0])
    np.testing.assert_allclose(states[-1], [1.2, 0.4, -0.3, -1.1, 0.5, 1.2, 0.3], atol=1e-3)
    speeds = np.abs(np.diff(states, axis=0)).max() / trajectory.tau
    assert speeds == pytest.approx(result.peak_speed)


def test_goals_and_weights_change_per_step_between_solves(root):
    trajectory = oxotica.Trajectory.from_yaml(str(root / "configs/problems/lwr_smooth_motion.yaml"))
    first = trajectory.solve().trajectory
    # The goal posture at step 25 too: the middle of the motion moves towards it.
    trajectory.set_rho("goal_posture", 100.0, step=25)
    halfway = trajectory.solve().trajectory
    goal = np.array([1.2, 0.4, -0.3, -1.1, 0.5, 1.2, 0.3])
    assert np.linalg.norm(halfway[25] - goal) < 0.5 * np.linalg.norm(first[25] - goal)
    # A new goal for every step replaces the posture everywhere it has weight.
    trajectory.set_goal("goal_posture", np.zeros(7))
    assert np.abs(trajectory.solve().trajectory[-1]).max() < 1e-2
    with pytest.raises(oxotica.ProblemError, match="no step 51"):
        trajectory.set_rho("goal_posture", 1.0, step=51)
    with pytest.raises(oxotica.ProblemError, match="no task named 'nope'"):
        trajectory.set_goal("nope", np.zeros(7))


def test_the_constrained_reach_keeps_clear_of_the_posts_between_its_steps(root):
    trajectory = oxotica.Trajectory.from_yaml(str(root / "configs/problems/lwr_posts_trajectory.yaml"))
    result = trajectory.solve()
    assert result.success, result
    worst = trajectory.worst_between_steps(result.trajectory, per_step=10)
    assert worst < 0.005, worst
    with pytest.raises(ValueError, match="states given"):
        trajectory.worst_between_steps(np.zeros((3, 7)))


def test_end_pose_and_trajectory_configs_are_told_apart(root, reach_yaml):
    with pytest.raises(oxotica.ConfigError, match="Trajectory takes the time-indexed types"):
        oxotica.Trajectory.from_yaml(reach_yaml)
    with pytest.raises(oxotica.ConfigError, match="is a trajectory problem"):
        oxotica.Problem.from_yaml(str(root / "configs/problems/lwr_smooth_motion.yaml"))
