//! DynamicTimeIndexedShooting: every node's derivatives against central differences, the
//! bundled swing-up and reach solved as their configs promise, and bad input refused by name.

use std::path::{Path, PathBuf};

use oxotica_problems::compose::ComposedShooting;
use oxotica_solvers::ddp::NodeDerivatives;
use oxotica_solvers::{ShootingProblem, Status};

fn repo(path: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..").join(path)
}

fn load(config: &str) -> ComposedShooting {
    oxotica_problems::load(&repo(config)).unwrap().shooting().unwrap()
}

/// Central differences of a running node's transition and cost in each of `x`'s and `u`'s
/// entries, against the analytic `F_x`, `F_u`, `L_x`, `L_u`.
fn worst_node_error(problem: &mut dyn ShootingProblem, t: usize, x: &[f64], u: &[f64]) -> [f64; 4] {
    let (nx, nu) = (problem.state_dim(), problem.control_dim());
    let mut d = NodeDerivatives::new(nx, nu);
    problem.running_derivatives(t, x, u, &mut d).unwrap();
    let h = 1e-6;
    let mut next_plus = vec![0.0; nx];
    let mut next_minus = vec![0.0; nx];
    let mut errors = [0.0f64; 4];
    let scale = |a: f64, b: f64| (a - b).abs() / b.abs().max(1.0);
    for i in 0..nx + nu {
        let (mut xp, mut up) = (x.to_vec(), u.to_vec());
        let (mut xm, mut um) = (x.to_vec(), u.to_vec());
        if i < nx {
            xp[i] += h;
            xm[i] -= h;
        } else {
            up[i - nx] += h;
            um[i - nx] -= h;
        }
        let cost_plus = problem.running(t, &xp, &up, &mut next_plus).unwrap();
        let cost_minus = problem.running(t, &xm, &um, &mut next_minus).unwrap();
        for r in 0..nx {
            let numeric = (next_plus[r] - next_minus[r]) / (2.0 * h);
            let analytic = if i < nx { d.fx[(r, i)] } else { d.fu[(r, i - nx)] };
            let k = if i < nx { 0 } else { 1 };
            errors[k] = errors[k].max(scale(analytic, numeric));
        }
        let numeric = (cost_plus - cost_minus) / (2.0 * h);
        if i < nx {
            errors[2] = errors[2].max(scale(d.lx[i], numeric));
        } else {
            errors[3] = errors[3].max(scale(d.lu[i - nx], numeric));
        }
    }
    errors
}

/// A bundled config with its integrator replaced.
fn load_with_integrator(config: &str, integrator: oxotica_problems::Integrator) -> ComposedShooting {
    let file = repo(config);
    let mut parsed = oxotica_problems::Config::from_file(&file).unwrap();
    match &mut parsed.problem.kind {
        oxotica_problems::ProblemKind::Shooting(s) => s.integrator = integrator,
        _ => panic!("{config} is a shooting config"),
    }
    oxotica_problems::compose(parsed, &file).unwrap().shooting().unwrap()
}

#[test]
fn every_node_derivative_matches_central_differences() {
    for integrator in [oxotica_problems::Integrator::SemiImplicitEuler, oxotica_problems::Integrator::RungeKutta4] {
        node_derivatives_match(load_with_integrator("configs/problems/panda_reach_dynamics.yaml", integrator));
    }
}

fn node_derivatives_match(mut composed: ComposedShooting) {
    use rand::rngs::StdRng;
    use rand::{RngExt, SeedableRng};
    let integrator = composed.problem.settings().integrator;
    let problem = &mut composed.problem;
    let (nx, nu) = (problem.state_dim(), problem.control_dim());
    let mut rng = StdRng::seed_from_u64(5);
    let mut worst = [0.0f64; 4];
    for _ in 0..20 {
        let x: Vec<f64> =
            (0..nx).map(|i| if i < nu { 2.0 * rng.random::<f64>() - 1.0 } else { rng.random::<f64>() - 0.5 }).collect();
        let u: Vec<f64> = (0..nu).map(|_| 20.0 * (rng.random::<f64>() - 0.5)).collect();
        let t = rng.random_range(0..problem.horizon());
        for (w, e) in worst.iter_mut().zip(worst_node_error(problem, t, &x, &u)) {
            *w = w.max(e);
        }
    }
    for (name, error) in ["F_x", "F_u", "L_x", "L_u"].iter().zip(worst) {
        // The costs' Gauss-Newton Hessian is not checked here: L_x is exact, L_xx approximate.
        assert!(error < 1e-6, "{integrator:?}: {name} differs from central differences by {error:e}");
    }
}

#[test]
fn the_pendulum_swings_up_within_its_torque_limit() {
    // The same swing-up integrated by Runge-Kutta: its own optimum, upright at the limit too.
    let mut rk4 =
        load_with_integrator("configs/problems/pendulum_swing_up.yaml", oxotica_problems::Integrator::RungeKutta4);
    let result = rk4.solver.solve(&mut rk4.problem, &[], &[], false);
    assert_eq!(result.status, Status::Converged, "rk4: {}", result.message);
    let last = result.xs.last().unwrap();
    assert!((last[0] - std::f64::consts::PI).abs() < 1e-2 && last[1].abs() < 1e-2, "rk4 ends at {last:?}");
    assert!(result.us.iter().all(|u| u[0].abs() <= 2.0));
    let mut composed = load("configs/problems/pendulum_swing_up.yaml");
    assert_eq!(composed.solver_name, "BoxFDDP");
    let (_, upper) = composed.problem.control_bounds().map(|(l, u)| (l.to_vec(), u.to_vec())).unwrap();
    assert_eq!(upper, vec![2.0], "the URDF's effort limit");
    let result = composed.solver.solve(&mut composed.problem, &[], &[], false);
    assert_eq!(result.status, Status::Converged, "{}", result.message);
    let last = result.xs.last().unwrap();
    assert!((last[0] - std::f64::consts::PI).abs() < 1e-2 && last[1].abs() < 1e-2, "ends at {last:?}");
    let peak = result.us.iter().map(|u| u[0].abs()).fold(0.0, f64::max);
    assert!(peak <= 2.0, "peak torque {peak}");
    // m g l = 4.9 N m > 2: it cannot lift the arm directly, so the limit binds while pumping.
    assert_eq!(peak, 2.0);
    assert!(result.max_gap < 1e-12);
}

#[test]
fn the_panda_reaches_its_point_at_rest() {
    let mut composed = load("configs/problems/panda_reach_dynamics.yaml");
    let gravity = composed.problem.gravity_controls().unwrap();
    let us = vec![gravity; composed.problem.horizon()];
    let result = composed.solver.solve(&mut composed.problem, &[], &us, false);
    assert_eq!(result.status, Status::Converged, "{}", result.message);
    let last = result.xs.last().unwrap();
    let robot = composed.problem.core().kinematics().robot().clone();
    let mut kinematics = oxotica_core::Kinematics::new(robot);
    let tcp = kinematics.add_frame(oxotica_core::FrameRequest::link("panda_hand_tcp")).unwrap();
    kinematics.update(&last[..7]).unwrap();
    let reached = kinematics.pose(tcp).translation.vector;
    let miss = (reached - nalgebra::Vector3::new(0.4, 0.3, 0.4)).norm();
    assert!(miss < 5e-3, "the hand ends {miss} m from the goal");
    assert!(last[7..].iter().all(|v| v.abs() < 2e-2), "at rest: {:?}", &last[7..]);
}

fn config_error(yaml: &str) -> String {
    let file = repo("configs/problems/inline.yaml");
    let config = oxotica_problems::Config::from_str(yaml, &file);
    match config.and_then(|c| oxotica_problems::compose(c, &file)) {
        Ok(_) => panic!("accepted: {yaml}"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn bad_shooting_configs_are_refused_by_name() {
    let base = r#"
robot: {urdf: ../robots/pendulum.urdf}
problem:
  type: DynamicTimeIndexedShooting
  steps: 10
  KEY
  cost: [{map: JointPose, params: {nominal: [3.0]}}]
solver: {type: SOLVER}
"#;
    let with = |key: &str, solver: &str| base.replace("KEY", key).replace("SOLVER", solver);
    let cases = [
        (with("tau: 0.0", "BoxFDDP"), "problem.tau: must be a positive time step"),
        (with("tau: .nan", "BoxFDDP"), "problem.tau"),
        (with("integrator: rk5", "BoxFDDP"), "'rk5' is not an integrator"),
        (with("damping: viscous", "BoxFDDP"), "problem.damping: 'viscous': give urdf"),
        (with("control_limits: -1.0", "BoxFDDP"), "problem.control_limits[0]: must be >= 0"),
        (with("control_weight: [1, 2]", "BoxFDDP"), "problem.control_weight: 2 values"),
        (with("velocity_weight: -1.0", "BoxFDDP"), "velocity_weight"),
        (with("margin: 0.1", "BoxFDDP"), "only the Sampling type takes it"),
        (with("tau: 0.01", "Sqp"), "Sqp solves kinematic problems; DynamicTimeIndexedShooting takes one of"),
        (with("tau: 0.01", "FDDP, params: {regularization_factor: 0.5}"), "regularization_factor: must be > 1"),
        (
            base.replace("steps: 10", "steps: 0").replace("KEY", "").replace("SOLVER", "FDDP"),
            "problem.steps: must be at least 1",
        ),
    ];
    for (yaml, expected) in cases {
        let message = config_error(&yaml);
        assert!(message.contains(expected), "expected '{expected}' in: {message}");
    }
    // A kinematic problem given a shooting solver, and a robot without inertials.
    let reach = std::fs::read_to_string(repo("configs/problems/lwr_reach.yaml")).unwrap();
    let message = config_error(&reach.replace("type: LevenbergMarquardt", "type: FDDP"));
    assert!(
        message.contains("FDDP solves DynamicTimeIndexedShooting problems; this problem is BoundedEndPose"),
        "{message}"
    );
    let lwr =
        with("tau: 0.01", "FDDP").replace("pendulum.urdf", "kuka_lwr.urdf").replace("[3.0]", "[0, 0, 0, 0, 0, 0, 0]");
    let message = config_error(&lwr);
    assert!(message.contains("has no <inertial>"), "{message}");
}

#[test]
fn model_predictive_control_tracks_a_moving_point_within_the_torque_limits() {
    use oxotica_problems::mpc::{MpcSettings, run_mpc};
    let mut composed = load("configs/problems/panda_track_dynamics.yaml");
    let settings = MpcSettings {
        task: "reach".into(),
        frame: "panda_hand_tcp".into(),
        radius: 0.1,
        period: 2.0,
        duration: 1.0,
        iterations: 1,
        plant_substeps: 10,
        settle: 0.3,
    };
    let report = run_mpc(&mut composed, &settings).unwrap();
    assert_eq!(report.cycles.len(), 100);
    // The reference moves at 0.31 m/s; with its future as the nodes' goals, one iteration a
    // cycle keeps within 2 mm of it (one goal over the horizon trailed it by 7 mm).
    assert!(report.mean_error < 2e-3 && report.max_error < 3e-3, "{} / {}", report.mean_error, report.max_error);
    assert!(report.peak_torque_ratio.unwrap() <= 1.0);
    // The frame really moved round: the reference's last point is 0.1 m * sqrt(2) from its first.
    let (first, last) = (report.cycles[0].position, report.cycles[99].position);
    // A goal for a node past the horizon is refused.
    let id = composed.problem.task_id("reach").unwrap();
    assert!(composed.problem.set_goal_at(id, 31, &[0.0, 0.0, 0.0]).unwrap_err().to_string().contains("nodes 0 to 30"));
    assert!(composed.problem.set_weight_at("reach", 31, 1.0).unwrap_err().to_string().contains("nodes 0 to 30"));
    let moved = ((last[0] - first[0]).powi(2) + (last[1] - first[1]).powi(2)).sqrt();
    assert!(moved > 0.1, "the hand moved {moved} m");
}

/// A config's text with `from` replaced, composed as if it were the bundled file.
fn load_edited(config: &str, edits: &[(&str, &str)]) -> ComposedShooting {
    let file = repo(config);
    let mut text = std::fs::read_to_string(&file).unwrap();
    for (from, to) in edits {
        assert!(text.contains(from), "{config} has no '{from}'");
        text = text.replace(from, to);
    }
    let parsed = oxotica_problems::Config::from_str(&text, &file).unwrap();
    oxotica_problems::compose(parsed, &file).unwrap().shooting().unwrap()
}

#[test]
fn derivatives_hold_underactuated_with_state_bounds_and_robust_losses() {
    // The acrobot drives its elbow alone: F_u is the elbow's column of the dynamics.
    for integrator in [oxotica_problems::Integrator::SemiImplicitEuler, oxotica_problems::Integrator::RungeKutta4] {
        let acrobot = load_with_integrator("configs/problems/acrobot_swing_up.yaml", integrator);
        assert_eq!(acrobot.problem.actuated_joint_names(), vec!["elbow"]);
        node_derivatives_match(acrobot);
    }
    // With the URDF's damping and its friction smoothed over 0.3 rad/s (the random speeds,
    // within +-0.5 rad/s, cross the smoothing).
    let rough = "actuated: [elbow]\n  damping: urdf\n  friction: urdf\n  friction_speed: 0.3";
    node_derivatives_match(load_edited(
        "configs/problems/acrobot_swing_up.yaml",
        &[("actuated: [elbow]\n", &format!("{rough}\n"))],
    ));
    // The Panda with bounds the random states cross (|q| <= 1, |v| <= 0.5 drawn) and a Huber
    // then a pseudo-Huber loss whose delta the residuals cross.
    for loss in ["{type: huber, delta: 0.3}", "{type: pseudo_huber, delta: 0.3}"] {
        let bounds = "steps: 100\n  state_bounds: {position: [[-0.5, 0.5], [-0.5, 0.5], [-0.5, 0.5], [-2.0, -0.2], \
                      [-0.5, 0.5], [-0.5, 0.5], [-0.5, 0.5]], velocity: 0.2}";
        let composed = load_edited(
            "configs/problems/panda_reach_dynamics.yaml",
            &[("steps: 100", bounds), ("name: reach", &format!("name: reach\n      loss: {loss}"))],
        );
        node_derivatives_match(composed);
    }
}

#[test]
fn a_huber_loss_pulls_with_a_bounded_gradient_and_an_exact_hessian_on_a_linear_map() {
    // JointPose is linear (J = 1): the loss's Hessian is exact, and beyond delta the gradient of
    // 1/2 w f(r^2) is w delta sign(r), however far the goal.
    let delta = 0.2;
    let mut composed = load_edited(
        "configs/problems/pendulum_swing_up.yaml",
        &[("name: upright", &format!("name: upright\n      loss: {{type: huber, delta: {delta}}}"))],
    );
    let problem = &mut composed.problem;
    let (nx, nu, tau) = (problem.state_dim(), problem.control_dim(), problem.settings().tau);
    let (rho, goal) = (1e-2, std::f64::consts::PI);
    let mut d = NodeDerivatives::new(nx, nu);
    for q in [0.0, 1.0, 2.9, 3.0, 3.25, 5.0] {
        let x = [q, 0.3];
        problem.running_derivatives(5, &x, &[0.1], &mut d).unwrap();
        let r: f64 = q - goal;
        // The task's part of l_q (the state regularisation on q is zero: position_weight 0).
        let expected = if r.abs() <= delta { tau * rho * r } else { tau * rho * delta * r.signum() };
        assert!((d.lx[0] - expected).abs() < 1e-15, "q = {q}: l_q {} vs {expected}", d.lx[0]);
        let hessian = if r.abs() <= delta { tau * rho } else { 0.0 };
        assert!((d.lxx[(0, 0)] - hessian).abs() < 1e-15, "q = {q}: l_qq {} vs {hessian}", d.lxx[(0, 0)]);
    }
}

#[test]
fn state_bounds_keep_a_joint_inside_a_range_the_free_reach_leaves() {
    use oxotica_solvers::Status;
    let mut free = load("configs/problems/panda_reach_dynamics.yaml");
    let result = free.solver.solve(&mut free.problem, &[], &[], false);
    let widest = result.xs.iter().map(|x| x[2]).fold(0.0, f64::max);
    assert!(widest > 0.5, "the free reach turns joint 3 to {widest}");
    let pairs = "[[-2.8973, 2.8973], [-1.7628, 1.7628], [-0.3, 0.3], [-3.0718, -0.0698], [-2.8973, 2.8973], \
                 [-0.0175, 3.7525], [-2.8973, 2.8973]]";
    let mut bounded = load_edited(
        "configs/problems/panda_reach_dynamics.yaml",
        &[("steps: 100", &format!("steps: 100\n  state_bounds: {{position: {pairs}}}"))],
    );
    let result = bounded.solver.solve(&mut bounded.problem, &[], &[], false);
    assert_eq!(result.status, Status::Converged, "{}", result.message);
    let excess = result.xs.iter().map(|x| bounded.problem.state_bound_violation(x)).fold(0.0, f64::max);
    // A penalty: pressed against the bound it exceeds it by about the pull over its weight.
    assert!(excess < 1e-3, "joint 3 leaves its bound by {excess} rad");
    let last = result.xs.last().unwrap();
    let robot = bounded.problem.core().kinematics().robot().clone();
    let mut kinematics = oxotica_core::Kinematics::new(robot);
    let tcp = kinematics.add_frame(oxotica_core::FrameRequest::link("panda_hand_tcp")).unwrap();
    kinematics.update(&last[..7]).unwrap();
    let miss = (kinematics.pose(tcp).translation.vector - nalgebra::Vector3::new(0.4, 0.3, 0.4)).norm();
    assert!(miss < 1e-2, "the bounded reach ends {miss} m from the goal");
}

#[test]
fn the_acrobot_stands_up_on_its_passive_shoulder() {
    let mut composed = load("configs/problems/acrobot_swing_up.yaml");
    assert_eq!(composed.problem.control_dim(), 1);
    let result = composed.solver.solve(&mut composed.problem, &[], &[], false);
    assert_eq!(result.status, Status::Converged, "{}", result.message);
    let last = result.xs.last().unwrap();
    assert!((last[0] - std::f64::consts::PI).abs() < 5e-3 && last[1].abs() < 5e-3, "ends at {last:?}");
    assert!(last[2].abs() < 0.1 && last[3].abs() < 0.1, "ends moving: {last:?}");
    assert!(result.us.iter().all(|u| u.len() == 1 && u[0].abs() <= 20.0));
    // The shoulder is passive: every node's rollout, with no torque there, is the trajectory.
    assert!(result.max_gap < 1e-12);
}

#[test]
fn a_joint_pose_goal_given_as_goal_is_the_same_as_its_nominal() {
    let mut nominal = load("configs/problems/pendulum_swing_up.yaml");
    let mut goal = load_edited(
        "configs/problems/pendulum_swing_up.yaml",
        &[("params: {nominal: [3.141592653589793]}", "goal: [3.141592653589793]")],
    );
    let id = nominal.problem.task_id("upright").unwrap();
    for q in [0.0, 1.0, 3.0] {
        assert_eq!(nominal.problem.task_residual(id, &[q]).unwrap(), goal.problem.task_residual(id, &[q]).unwrap());
    }
    let message = config_error(
        &std::fs::read_to_string(repo("configs/problems/pendulum_swing_up.yaml"))
            .unwrap()
            .replace("params: {nominal: [3.141592653589793]}", "goal: [1.0, 2.0]"),
    );
    assert!(message.contains("problem.cost[0]") && message.contains("2 values"), "{message}");
}

#[test]
fn bad_actuation_bounds_and_losses_are_refused_by_name() {
    let acrobot = std::fs::read_to_string(repo("configs/problems/acrobot_swing_up.yaml")).unwrap();
    let with = |from: &str, to: &str| {
        assert!(acrobot.contains(from));
        acrobot.replace(from, to)
    };
    let cases = [
        (
            with("\n  actuated: [elbow]", "\n  actuated: [wrist]"),
            "problem.actuated[0]: 'wrist' is not a controlled joint",
        ),
        (with("\n  actuated: [elbow]", "\n  actuated: [elbow, elbow]"), "problem.actuated[1]: 'elbow' is listed twice"),
        (with("\n  actuated: [elbow]", "\n  actuated: []"), "problem.actuated: lists no joint"),
        (
            with("\n  actuated: [elbow]", "\n  actuated: [elbow]\n  control_limits: [1, 2]"),
            "problem.control_limits: 2 values",
        ),
        (
            with("control_weight: 1.0e-2", "control_weight: [1, 1]"),
            "problem.control_weight: 2 values; the robot actuates 1",
        ),
        (with("\n  actuated: [elbow]", "\n  actuated: [elbow]\n  state_bounds: soft"), "problem.state_bounds: 'soft'"),
        (
            with("\n  actuated: [elbow]", "\n  actuated: [elbow]\n  state_bounds: {position: [[0, 1]]}"),
            "problem.state_bounds.position: 1 pairs",
        ),
        (
            with("\n  actuated: [elbow]", "\n  actuated: [elbow]\n  state_bounds: {position: [[1, 0], [0, 1]]}"),
            "position bounds of joint 'shoulder', [1, 0], are not an interval",
        ),
        (
            with("\n  actuated: [elbow]", "\n  actuated: [elbow]\n  state_bounds: {velocity: -1}"),
            "problem.state_bounds.velocity[0]: must be >= 0",
        ),
        (
            with("\n  actuated: [elbow]", "\n  actuated: [elbow]\n  state_bound_weight: 0"),
            "problem.state_bound_weight: must be positive",
        ),
        (
            with("name: upright", "name: upright\n      loss: {type: huber, delta: 0}"),
            "problem.cost[0].loss: delta must be a positive",
        ),
        (with("name: upright", "name: upright\n      loss: {type: cauchy}"), "unknown variant `cauchy`"),
        (with("\n  actuated: [elbow]", "\n  actuated: [elbow]\n  friction: wet"), "problem.friction: 'wet'"),
        (
            with("\n  actuated: [elbow]", "\n  actuated: [elbow]\n  friction_speed: 0.1"),
            "problem.friction_speed: smooths the URDF's friction",
        ),
        (
            with("\n  actuated: [elbow]", "\n  actuated: [elbow]\n  friction: urdf\n  friction_speed: 0"),
            "problem.friction_speed: must be a positive speed",
        ),
    ];
    for (yaml, expected) in cases {
        let message = config_error(&yaml);
        assert!(message.contains(expected), "expected '{expected}' in: {message}");
    }
    // A robust loss is a shooting problem's: a kinematic problem's cost refuses it.
    let reach = std::fs::read_to_string(repo("configs/problems/lwr_reach.yaml")).unwrap();
    let message = config_error(&reach.replacen("- map: ", "- loss: {type: huber, delta: 0.1}\n      map: ", 1));
    assert!(message.contains("loss: a robust loss is for DynamicTimeIndexedShooting costs"), "{message}");
}
