"""Task maps written in Python: registered by name, used from YAML, solved, FD-checked; a wrong
Jacobian is caught; errors in the map reach the user."""

import pickle

import numpy as np
import pytest

import oxotica


@oxotica.register_task_map(example={"frame": "lwr_flange", "height": 0.5})
class FrameHeight(oxotica.TaskMap):
    """phi = z(frame) - height: one row; J is the frame Jacobian's z row."""

    def __init__(self, frame: str, height: float = 0.0, jacobian_scale: float = 1.0):
        self.frames = [frame]
        self.frame, self.height, self.scale = frame, height, jacobian_scale
        self.dim = 1

    def set_goal(self, goal):
        (self.height,) = goal

    def update(self, ctx):
        z = ctx.pose(self.frame)[2, 3]
        return np.array([z - self.height]), self.scale * ctx.jacobian(self.frame)[2:3, :]


class Broken(oxotica.TaskMap):
    frames = ["lwr_flange"]
    dim = 2

    def update(self, ctx):
        raise RuntimeError("the map's own bug")


oxotica.register_task_map(Broken, name="BrokenMap")

YAML = """
robot: {{urdf: configs/robots/kuka_lwr.urdf, start: [0.0, 0.3, 0.0, -1.2, 0.0, 0.6, 0.0]}}
problem:
  type: BoundedEndPose
  cost:
    - {{map: {map}, name: height, params: {params}}}
    - {{map: JointPose, name: posture, rho: 1.0e-4, params: {{nominal: [0.0, 0.3, 0.0, -1.2, 0.0, 0.6, 0.0]}}}}
solver: {{type: LevenbergMarquardt, params: {{restarts: 0}}}}
"""


def test_a_python_map_from_yaml_solves(root, lwr_urdf):
    problem = oxotica.Problem.from_yaml_string(
        YAML.format(map="FrameHeight", params="{frame: lwr_grasp_frame, height: 0.8}"), base_dir=str(root)
    )
    result = problem.solve()
    assert result.success, result
    robot = oxotica.Robot.from_urdf(lwr_urdf)
    assert abs(robot.pose("lwr_grasp_frame", result.x)[2, 3] - 0.8) < 1e-4
    problem.set_goal("height", [0.5])
    assert abs(robot.pose("lwr_grasp_frame", problem.solve().x)[2, 3] - 0.5) < 1e-4
    # The same problem in parallel, and pickled (this module registers the map on import).
    assert all(r.success for r in problem.solve_many([{"height": [h]} for h in (0.4, 0.6, 0.7)], threads=2))
    assert pickle.loads(pickle.dumps(problem)).solve().success


def test_the_finite_difference_suite_passes_a_right_jacobian_and_catches_a_wrong_one():
    good = oxotica.check_task_map(FrameHeight("lwr_flange"), samples=50)
    assert good["passed"] and good["rows"] == 1 and good["max_rel_error"] < 1e-6, good
    wrong = oxotica.check_task_map(FrameHeight("lwr_flange", jacobian_scale=2.0), samples=50)
    assert not wrong["passed"] and wrong["max_rel_error"] > 0.1, wrong
    row, column, analytic, numeric = wrong["worst"]
    assert row == 0 and abs(analytic - 2 * numeric) < 1e-6
    unknown = oxotica.check_task_map(FrameHeight("lwr_hand"), samples=3)
    assert not unknown["passed"] and "unknown frame 'lwr_hand'" in unknown["failure"], unknown
    with pytest.raises(TypeError, match="TaskMap instance"):
        oxotica.check_task_map("FrameHeight")


def test_errors_of_a_python_map_reach_the_user(root):
    with pytest.raises(oxotica.ConfigError, match=r"problem.cost\[0\].params.*unexpected keyword argument 'frme'"):
        oxotica.Problem.from_yaml_string(YAML.format(map="FrameHeight", params="{frme: lwr_flange}"), base_dir=str(root))
    with pytest.raises(oxotica.ConfigError, match="unknown frame 'lwr_hand'"):
        oxotica.Problem.from_yaml_string(YAML.format(map="FrameHeight", params="{frame: lwr_hand}"), base_dir=str(root))
    broken = oxotica.Problem.from_yaml_string(YAML.format(map="BrokenMap", params="{}"), base_dir=str(root))
    with pytest.raises(oxotica.ProblemError, match="task 'height'.*the map's own bug"):
        broken.evaluate(broken.start)
    result = broken.solve()
    assert not result.success and "the map's own bug" in result.reason, result
    with pytest.raises(ValueError, match="built-in task map"):
        oxotica.register_task_map(FrameHeight, name="EffPos")
    with pytest.raises(TypeError, match="subclass of oxotica.TaskMap"):
        oxotica.register_task_map(int)
    report = oxotica.check_task_map(Broken(), samples=5)
    assert not report["passed"] and "the map's own bug" in report["error"]


def test_a_python_map_is_in_the_one_registry_and_its_suite():
    listed = {p["name"]: p for p in oxotica.plugins("task_map")}
    assert listed["FrameHeight"]["run_time"] and not listed["EffPos"]["run_time"]
    assert listed["FrameHeight"]["doc"].startswith("phi = z(frame) - height")
    assert '"frame": "lwr_flange"' in listed["FrameHeight"]["example_params"]
    (good,) = oxotica.check_jacobians("FrameHeight", samples=20)
    assert good["passed"] and good["rows"] == 1, good
    (broken,) = oxotica.check_jacobians("BrokenMap", samples=5)
    assert not broken["passed"], broken
