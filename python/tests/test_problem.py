"""Problem: YAML, goals and weights, evaluation, solving one and many, errors, pickling."""

import pickle

import numpy as np
import pytest

import oxotica

NO_RESTARTS = """
robot:
  urdf: configs/robots/kuka_lwr.urdf
  start: [0.0, 0.3, 0.0, -1.2, 0.0, 0.6, 0.0]
problem:
  type: BoundedEndPose
  cost:
    - {map: EffPos, name: reach, goal: [0.4, 0.1, 0.6], params: {frame: lwr_grasp_frame}}
    - {map: JointPose, name: posture, rho: 1.0e-4, params: {nominal: [0.0, 0.3, 0.0, -1.2, 0.0, 0.6, 0.0]}}
solver:
  type: LevenbergMarquardt
  params: {max_iterations: 200, restarts: 0}
"""


def reachable_points(robot, count, seed):
    return [robot.pose("lwr_grasp_frame", q)[:3, 3] for q in robot.random_states(count, seed=seed)]


def test_solve_reaches_the_yaml_goal(reach_yaml, lwr_urdf):
    problem = oxotica.Problem.from_yaml(reach_yaml)
    assert problem.dof == 7 and problem.task_names == ["reach"] and problem.solver_name == "LevenbergMarquardt"
    assert problem.joints[0] == "lwr_a1"
    result = problem.solve()
    assert result.success and result.status == "Converged", result
    assert result.x.shape == (7,) and result.iterations > 0 and result.solve_time > 0
    assert "tolerance" in result.reason
    robot = oxotica.Robot.from_urdf(lwr_urdf)
    pose = robot.pose("lwr_grasp_frame", result.x)
    np.testing.assert_allclose(pose[:3, 3], [-0.73776, -0.165355, 0.345612], atol=1e-5)
    lower, upper = problem.bounds
    assert np.all(result.x >= lower - 1e-12) and np.all(result.x <= upper + 1e-12)


def test_goals_as_numbers_poses_and_dicts(root, lwr_urdf):
    robot = oxotica.Robot.from_urdf(lwr_urdf)
    problem = oxotica.Problem.from_yaml(str(root / "configs/problems/lwr_reach.yaml"))
    target = robot.pose("lwr_grasp_frame", [0.1, 0.5, -0.2, -1.0, 0.3, 0.7, 0.2])
    problem.set_goal("reach", target)
    result = problem.solve()
    assert result.success, result
    np.testing.assert_allclose(robot.pose("lwr_grasp_frame", result.x), target, atol=1e-5)
    problem.set_goal("reach", {"position": target[:3, 3], "quaternion": [0, 0, 0, 1]})
    problem.set_goal("reach", {"position": [0.3, 0.2, 0.5], "rpy": [0.0, 3.14159, 0.0]})
    with pytest.raises(ValueError, match="unknown key 'pos'"):
        problem.set_goal("reach", {"pos": [0, 0, 0]})
    with pytest.raises(ValueError, match="not a rotation"):
        problem.set_goal("reach", np.diag([2.0, 1.0, 1.0, 1.0]))
    with pytest.raises(oxotica.ProblemError, match="EffFrame needs a pose goal"):
        problem.set_goal("reach", [1.0, 2.0, 3.0])
    with pytest.raises(oxotica.ProblemError, match="no task named 'grasp'; tasks: reach"):
        problem.set_goal("grasp", [1.0, 2.0, 3.0])
    with pytest.raises(ValueError, match="not finite"):
        problem.set_goal("reach", {"position": [np.nan, 0, 0]})


def test_evaluate_gives_the_weighted_residual_and_its_jacobian(root):
    problem = oxotica.Problem.from_yaml_string(NO_RESTARTS, base_dir=str(root))
    x = problem.start
    phi, jac = problem.evaluate(x)
    assert phi.shape == (10,) and jac.shape == (10, 7)
    h = 1e-6
    for j in range(7):
        dx = np.zeros(7)
        dx[j] = h
        numeric = (problem.evaluate(x + dx)[0] - problem.evaluate(x - dx)[0]) / (2 * h)
        np.testing.assert_allclose(numeric, jac[:, j], atol=1e-7)
    problem.set_rho("posture", 4e-4)
    assert np.allclose(problem.evaluate(x)[0][3:], 2 * phi[3:])
    blocks = problem.evaluate_all(x)
    assert blocks["equality"].shape == (0,) and blocks["inequality_jacobian"].shape == (0, 7)
    with pytest.raises(oxotica.ProblemError, match="weight must be positive"):
        problem.set_rho("posture", -1.0)
    with pytest.raises(ValueError, match="x has 2 values, expected 7"):
        problem.evaluate([0, 0])


def test_solve_many_equals_one_by_one_solves(root, lwr_urdf):
    robot = oxotica.Robot.from_urdf(lwr_urdf)
    goals = [{"reach": p} for p in reachable_points(robot, 24, seed=5)]
    problem = oxotica.Problem.from_yaml_string(NO_RESTARTS, base_dir=str(root))
    problem.set_rho("posture", 2e-4)
    batch = problem.solve_many(goals, threads=2)
    assert len(batch) == 24
    for goal, parallel in zip(goals, batch):
        problem.set_goal("reach", goal["reach"])
        single = problem.solve()
        assert single.status == parallel.status and single.iterations == parallel.iterations
        np.testing.assert_array_equal(single.x, parallel.x)
    assert sum(r.success for r in batch) >= 20
    with pytest.raises(ValueError, match="every set must name the same tasks"):
        problem.solve_many([{"reach": [0.4, 0, 0.6]}, {"posture": [0.0] * 7}])
    with pytest.raises(ValueError, match="no task named 'grasp'"):
        problem.solve_many([{"grasp": [0.4, 0, 0.6]}])
    with pytest.raises(TypeError, match=r"goals\[0\] must be a dict"):
        problem.solve_many([[0.4, 0, 0.6]])
    assert problem.solve_many([]) == []


def test_a_solver_swap_and_constrained_problems(root):
    problem = oxotica.Problem.from_yaml(str(root / "configs/problems/lwr_reach.yaml"))
    assert problem.solve(solver="Sqp").success
    with pytest.raises(ValueError, match="unknown solver 'Newton'"):
        problem.solve(solver="Newton")
    constrained = oxotica.Problem.from_yaml(str(root / "configs/problems/lwr_collision_reach.yaml"))
    with pytest.raises(ValueError, match="LevenbergMarquardt cannot solve this problem"):
        constrained.solve(solver="LevenbergMarquardt")
    result = constrained.solve()
    assert result.max_violation <= 1e-6, result
    # The SQP's QPs (dense here): two collision rows end active, so rows were added.
    assert result.qp_iterations >= 2 and problem.solve().qp_iterations == 0


def test_config_errors_carry_the_cli_message(root):
    with pytest.raises(oxotica.ConfigError, match=r"problem_unknown_map.yaml: problem.cost\[0\].map: unknown task map 'EffFrames'"):
        oxotica.Problem.from_yaml(str(root / "tests/bad_inputs/problem_unknown_map.yaml"))
    with pytest.raises(oxotica.ConfigError, match="robot.held.lwr_a2"):
        oxotica.Problem.from_yaml(str(root / "tests/bad_inputs/problem_held_controlled.yaml"))
    with pytest.raises(oxotica.ConfigError, match="cannot read"):
        oxotica.Problem.from_yaml("/no/such.yaml")
    with pytest.raises(oxotica.ConfigError, match="missing field `robot`"):
        oxotica.Problem.from_yaml_string("problem: {type: EndPose}")
    with pytest.raises(ValueError, match=r"x0\[0\] is not finite"):
        oxotica.Problem.from_yaml(str(root / "configs/problems/lwr_reach.yaml")).solve(x0=[np.inf] + [0.0] * 6)


def test_pickle_keeps_goals_and_weights(root):
    problem = oxotica.Problem.from_yaml_string(NO_RESTARTS, base_dir=str(root))
    problem.set_goal("reach", [0.3, -0.2, 0.7])
    problem.set_rho("posture", 3e-4)
    copy = pickle.loads(pickle.dumps(problem))
    x = problem.start + 0.1
    np.testing.assert_array_equal(copy.evaluate(x)[0], problem.evaluate(x)[0])
    np.testing.assert_array_equal(copy.solve().x, problem.solve().x)
    pose_problem = oxotica.Problem.from_yaml(str(root / "configs/problems/lwr_reach.yaml"))
    pose_problem.set_goal("reach", {"position": [0.3, 0.2, 0.5], "rpy": [0.0, 3.0, 0.2]})
    copy = pickle.loads(pickle.dumps(pose_problem))
    np.testing.assert_allclose(copy.evaluate(copy.start)[0], pose_problem.evaluate(pose_problem.start)[0], atol=1e-12)
