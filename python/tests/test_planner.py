"""Planner: a Sampling problem from YAML, RRT-Connect's path as an array, seeded, re-checked
state by state, timed within the URDF's limits; bad starts and goals are statuses, bad input
an exception."""

import numpy as np
import pytest

import oxotica

START = [-1.46981, 0.96160, 1.16906, 1.87818, 0.82207, -1.63398, 2.69890]
GOAL = [1.2, 0.9, -1.1, 1.8, 0.8, -1.6, 0.0]


def test_a_path_round_the_posts_is_valid_along_its_length_and_seeded(root):
    planner = oxotica.Planner.from_yaml(str(root / "configs/problems/lwr_posts_plan.yaml"))
    assert planner.planner_name == "RRTConnect" and planner.joints[0] == "lwr_a1"
    lower, upper = planner.bounds
    assert len(lower) == 7 and all(lo < hi for lo, hi in zip(lower, upper))
    assert planner.resolution == 0.002
    np.testing.assert_allclose(planner.start, START)
    np.testing.assert_allclose(planner.goals, [GOAL])
    plan = planner.plan()
    assert plan.success, plan
    path = plan.path
    assert path.shape[1] == 7 and path.shape[0] >= 2
    np.testing.assert_allclose(path[0], START)
    np.testing.assert_allclose(path[-1], GOAL)
    assert plan.length <= plan.raw_length + 1e-9
    # Every state along every segment (at 2 mrad) is valid.
    for a, b in zip(path[:-1], path[1:]):
        steps = int(np.ceil(np.abs(b - a).max() / 0.002))
        for f in np.linspace(0.0, 1.0, steps + 1):
            assert planner.is_valid(a + f * (b - a)), planner.why_invalid(a + f * (b - a))
    assert planner.path_valid(path) and planner.path_valid(path, resolution=0.005)
    # Straight through the posts from the start to the goal is not.
    assert not planner.path_valid([START, GOAL])
    with pytest.raises(ValueError):
        planner.path_valid(path, resolution=0.0)
    again = oxotica.Planner.from_yaml(str(root / "configs/problems/lwr_posts_plan.yaml")).plan()
    np.testing.assert_array_equal(again.path, path)
    # Its own start and goal given explicitly; several goals: any is reached.
    other = planner.plan(start=START, goal=np.array([GOAL, GOAL]))
    assert other.success


def test_a_timed_path_keeps_the_velocity_limits(root):
    planner = oxotica.Planner.from_yaml(str(root / "configs/problems/lwr_posts_plan.yaml"), seed=3)
    path = planner.plan().path
    times, states = planner.timed(path, dt=0.01)
    assert states.shape == (len(times), 7)
    np.testing.assert_allclose(states[-1], GOAL)
    limits = np.array([1.919862, 1.919862, 2.234021, 2.234021, 3.560472, 3.211406, 3.211406])
    steps = np.diff(times)
    full = steps > 0.009
    speeds = np.abs(np.diff(states, axis=0))[full] / steps[full, None]
    assert (speeds <= limits * (1 + 1e-6)).all()


def test_invalid_starts_and_goals_are_statuses_and_bad_input_raises(root):
    planner = oxotica.Planner.from_yaml(str(root / "configs/problems/lwr_posts_plan.yaml"))
    # Folded down into the table.
    low = [0.0, -2.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    assert not planner.is_valid(low)
    assert "table" in planner.why_invalid(low)
    plan = planner.plan(start=low)
    assert plan.status == "InvalidStart" and "table" in plan.reason
    assert planner.plan(goal=low).status == "InvalidGoal"
    assert planner.why_invalid(START) is None
    with pytest.raises(ValueError):
        planner.plan(start=[0.0] * 6)
    with pytest.raises(ValueError, match="finite"):
        planner.plan(goal=[float("nan")] * 7)
    with pytest.raises(oxotica.ConfigError, match="planning problems"):
        oxotica.Planner.from_yaml(str(root / "configs/problems/lwr_reach.yaml"))
