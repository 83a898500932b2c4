"""Robot dynamics (RNEA, CRBA, ABA, their derivatives) and Shooting problems from Python."""

import numpy as np
import pytest

import oxotica

PANDA_JOINTS = [f"panda_joint{i}" for i in range(1, 8)]


@pytest.fixture
def panda(root):
    return oxotica.Robot.from_urdf(str(root / "configs/robots/panda.urdf"), joints=PANDA_JOINTS)


def test_the_algorithms_agree(panda):
    rng = np.random.default_rng(3)
    q, v, a = rng.uniform(-1, 1, 7), rng.uniform(-2, 2, 7), rng.uniform(-5, 5, 7)
    tau = panda.rnea(q, v, a)
    mass = panda.crba(q)
    assert mass.shape == (7, 7)
    np.testing.assert_allclose(mass, mass.T)
    np.testing.assert_allclose(mass @ a + panda.rnea(q, v, np.zeros(7)), tau, atol=1e-10)
    np.testing.assert_allclose(panda.aba(q, v, tau), a, atol=1e-9)
    np.testing.assert_allclose(panda.gravity(q), panda.rnea(q, np.zeros(7), np.zeros(7)), atol=1e-12)


def test_derivatives_match_finite_differences(panda):
    rng = np.random.default_rng(5)
    q, v, a = rng.uniform(-1, 1, 7), rng.uniform(-2, 2, 7), rng.uniform(-5, 5, 7)
    dq, dv = panda.rnea_derivatives(q, v, a)
    h = 1e-6
    numeric = np.column_stack([(panda.rnea(q + h * e, v, a) - panda.rnea(q - h * e, v, a)) / (2 * h) for e in np.eye(7)])
    np.testing.assert_allclose(dq, numeric, atol=1e-5)
    numeric = np.column_stack([(panda.rnea(q, v + h * e, a) - panda.rnea(q, v - h * e, a)) / (2 * h) for e in np.eye(7)])
    np.testing.assert_allclose(dv, numeric, atol=1e-5)
    tau = panda.rnea(q, v, a)
    ddq, ddq_dq, ddq_dv, minv = panda.aba_derivatives(q, v, tau)
    np.testing.assert_allclose(ddq, a, atol=1e-9)
    np.testing.assert_allclose(minv, np.linalg.inv(panda.crba(q)), atol=1e-8)
    np.testing.assert_allclose(ddq_dq, -minv @ dq, atol=1e-8)


def test_bad_input_is_an_error(panda, lwr_urdf):
    with pytest.raises(ValueError):
        panda.rnea(np.zeros(6), np.zeros(7), np.zeros(7))
    with pytest.raises(ValueError, match="not finite"):
        panda.aba(np.zeros(7), np.zeros(7), np.full(7, np.nan))
    lwr = oxotica.Robot.from_urdf(lwr_urdf)
    with pytest.raises(oxotica.UrdfError, match="has no <inertial>"):
        lwr.gravity(np.zeros(7))


def test_the_pendulum_swings_up(root):
    shooting = oxotica.Shooting.from_yaml(str(root / "configs/problems/pendulum_swing_up.yaml"))
    assert shooting.steps == 300
    result = shooting.solve()
    assert result.status == "Converged"
    assert result.xs.shape == (301, 2) and result.us.shape == (300, 1)
    np.testing.assert_allclose(result.xs[-1], [np.pi, 0.0], atol=1e-2)
    assert np.abs(result.us).max() <= 2.0
    with pytest.raises(oxotica.ConfigError, match="Shooting"):
        oxotica.Trajectory.from_yaml(str(root / "configs/problems/pendulum_swing_up.yaml"))


def test_the_acrobot_takes_one_torque_a_node(root):
    shooting = oxotica.Shooting.from_yaml(str(root / "configs/problems/acrobot_swing_up.yaml"))
    result = shooting.solve()
    assert result.status == "Converged"
    # Two joints, the elbow alone actuated: states (q, v) of 4, controls of 1.
    assert result.xs.shape == (401, 4) and result.us.shape == (400, 1)
    np.testing.assert_allclose(result.xs[-1][:2], [np.pi, 0.0], atol=5e-3)
    with pytest.raises(ValueError, match="2 columns, expected 1"):
        shooting.solve(np.zeros((400, 2)))


def test_a_receding_horizon_from_python(root):
    shooting = oxotica.Shooting.from_yaml(str(root / "configs/problems/panda_track_dynamics.yaml"))
    with pytest.raises(ValueError, match="at least 1"):
        shooting.solve_shifted(0)
    first = shooting.solve()
    assert first.status == "Converged"
    # The plant did what the plan said: the next cycle starts at x_1, the goal moved a little.
    shooting.set_initial_state(first.xs[1])
    for node in range(shooting.steps + 1):
        shooting.set_goal("reach", [0.307, 0.001 * node, 0.487], node=node)
    cycle = shooting.solve_shifted(iterations=1)
    assert cycle.iterations == 1 and cycle.xs.shape == first.xs.shape and cycle.us.shape == first.us.shape
    np.testing.assert_allclose(cycle.xs[0], first.xs[1], atol=1e-12)
    # One iteration from the shifted plan stays near its torques (the goal moved by 1 mm a node).
    assert np.abs(cycle.us[0] - first.us[1]).max() < 5.0
    with pytest.raises(ValueError, match="14 values|x has"):
        shooting.set_initial_state([0.0] * 3)
    with pytest.raises(oxotica.ProblemError, match="node 31"):
        shooting.set_goal("reach", [0.3, 0.0, 0.5], node=31)
