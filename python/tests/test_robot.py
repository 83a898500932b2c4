"""Robot: loading, joints, limits, FK and Jacobians (single and batch), errors, pickling."""

import pickle

import numpy as np
import pytest

import oxotica


def test_flange_at_zero_is_1_1785_m_up(lwr_urdf):
    robot = oxotica.Robot.from_urdf(lwr_urdf)
    assert robot.dof == 7
    assert robot.joints == [f"lwr_a{i}" for i in range(1, 8)]
    assert "lwr_flange" in robot.links
    pose = robot.pose("lwr_flange", np.zeros(7))
    assert pose.shape == (4, 4) and pose.flags.c_contiguous
    np.testing.assert_allclose(pose, [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 1.1785], [0, 0, 0, 1]], atol=1e-12)
    lower, upper = robot.limits
    np.testing.assert_allclose(upper[0], np.radians(170), atol=1e-6)
    assert np.all(lower < upper)


def test_jacobian_matches_finite_differences_of_the_pose(lwr_urdf):
    robot = oxotica.Robot.from_urdf(lwr_urdf)
    q = robot.random_states(1, seed=4)[0]
    pose, jac = robot.pose_and_jacobian("lwr_grasp_frame", q)
    assert jac.shape == (6, 7)
    np.testing.assert_allclose(robot.jacobian("lwr_grasp_frame", q), jac)
    h = 1e-6
    for j in range(7):
        dq = np.zeros(7)
        dq[j] = h
        plus, minus = robot.pose("lwr_grasp_frame", q + dq), robot.pose("lwr_grasp_frame", q - dq)
        np.testing.assert_allclose((plus[:3, 3] - minus[:3, 3]) / (2 * h), jac[:3, j], atol=1e-7)
        # Angular velocity: the axial vector of dR R^T.
        dr = (plus[:3, :3] - minus[:3, :3]) / (2 * h) @ pose[:3, :3].T
        np.testing.assert_allclose([dr[2, 1], dr[0, 2], dr[1, 0]], jac[3:, j], atol=1e-7)


def test_batches_equal_single_calls(lwr_urdf):
    robot = oxotica.Robot.from_urdf(lwr_urdf)
    qs = robot.random_states(5, seed=1)
    poses, jacs = robot.poses("lwr_flange", qs), robot.jacobians("lwr_flange", qs)
    assert poses.shape == (5, 4, 4) and jacs.shape == (5, 6, 7)
    for k, q in enumerate(qs):
        np.testing.assert_array_equal(poses[k], robot.pose("lwr_flange", q))
        np.testing.assert_array_equal(jacs[k], robot.jacobian("lwr_flange", q))
    np.testing.assert_array_equal(robot.random_states(3, seed=9), robot.random_states(3, seed=9))


def test_any_numeric_dtype_and_strides_are_accepted(lwr_urdf):
    robot = oxotica.Robot.from_urdf(lwr_urdf)
    q = np.arange(14, dtype=np.float64)[::2] * 0.1  # non-contiguous
    expected = robot.pose("lwr_flange", np.ascontiguousarray(q))
    np.testing.assert_array_equal(robot.pose("lwr_flange", q), expected)
    np.testing.assert_array_equal(robot.pose("lwr_flange", list(q)), expected)
    np.testing.assert_array_equal(robot.pose("lwr_flange", np.zeros(7, dtype=np.int32)), robot.pose("lwr_flange", [0.0] * 7))
    qs = np.asfortranarray(robot.random_states(4, seed=2))
    np.testing.assert_array_equal(robot.poses("lwr_flange", qs)[3], robot.pose("lwr_flange", qs[3]))


def test_bad_arguments_raise_clear_errors(lwr_urdf):
    robot = oxotica.Robot.from_urdf(lwr_urdf)
    with pytest.raises(ValueError, match="q has 3 values, expected 7"):
        robot.pose("lwr_flange", [0, 0, 0])
    with pytest.raises(ValueError, match=r"q\[2\] is not finite"):
        robot.pose("lwr_flange", [0, 0, np.nan, 0, 0, 0, 0])
    with pytest.raises(TypeError, match="1-D array"):
        robot.pose("lwr_flange", "zeros")
    with pytest.raises(TypeError, match="1-D array"):
        robot.pose("lwr_flange", np.zeros((7, 1)))
    with pytest.raises(ValueError, match="qs has 3 columns, expected 7"):
        robot.poses("lwr_flange", np.zeros((2, 3)))
    with pytest.raises(oxotica.KinematicsError, match="unknown frame 'lwr_hand'.*lwr_flange"):
        robot.pose("lwr_hand", np.zeros(7))
    with pytest.raises(oxotica.UrdfError, match="no/such.urdf"):
        oxotica.Robot.from_urdf("/no/such.urdf")
    with pytest.raises(oxotica.UrdfError, match="joint 'elbow'.*expected 3 numbers"):
        oxotica.Robot.from_urdf(str(lwr_urdf).replace("configs/robots/kuka_lwr.urdf", "tests/bad_inputs/urdf_bad_float.urdf"))
    with pytest.raises(oxotica.UrdfError, match="lwr_a9"):
        oxotica.Robot.from_urdf(lwr_urdf, joints=["lwr_a9"])
    assert issubclass(oxotica.UrdfError, oxotica.OxoticaError)


def test_controlled_subset_and_held_joints(lwr_urdf):
    full = oxotica.Robot.from_urdf(lwr_urdf)
    sub = oxotica.Robot.from_urdf(lwr_urdf, joints=["lwr_a2", "lwr_a4"], held={"lwr_a1": 0.3})
    assert sub.dof == 2 and sub.joints == ["lwr_a2", "lwr_a4"]
    np.testing.assert_allclose(sub.pose("lwr_flange", [0.5, -1.0]), full.pose("lwr_flange", [0.3, 0.5, 0, -1.0, 0, 0, 0]), atol=1e-12)


def test_pickle_round_trip(lwr_urdf):
    robot = oxotica.Robot.from_urdf(lwr_urdf, joints=["lwr_a1", "lwr_a2"], held={"lwr_a4": -1.0})
    copy = pickle.loads(pickle.dumps(robot))
    assert copy.joints == robot.joints
    np.testing.assert_array_equal(copy.pose("lwr_flange", [0.2, 0.4]), robot.pose("lwr_flange", [0.2, 0.4]))


def test_pose_and_jacobian_into_the_callers_arrays(lwr_urdf):
    robot = oxotica.Robot.from_urdf(lwr_urdf)
    q = robot.random_states(1, seed=8)[0]
    pose, jac = np.empty((4, 4)), np.empty((6, 7))
    assert robot.pose_and_jacobian_into("lwr_flange", q, pose, jac) is None
    expected_pose, expected_jac = robot.pose_and_jacobian("lwr_flange", q)
    np.testing.assert_array_equal(pose, expected_pose)
    np.testing.assert_array_equal(jac, expected_jac)
    with pytest.raises(ValueError, match="jacobian 6 x 7"):
        robot.pose_and_jacobian_into("lwr_flange", q, pose, np.empty((6, 6)))
    read_only = np.empty((4, 4))
    read_only.flags.writeable = False
    with pytest.raises(ValueError, match="writeable"):
        robot.pose_and_jacobian_into("lwr_flange", q, read_only, jac)
    with pytest.raises(ValueError, match="C-contiguous"):
        robot.pose_and_jacobian_into("lwr_flange", q, np.empty((4, 8))[:, ::2], jac)
    with pytest.raises(TypeError):
        robot.pose_and_jacobian_into("lwr_flange", q, np.empty((4, 4), dtype=np.float32), jac)
