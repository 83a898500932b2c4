//! Time-indexed problems: a linear trajectory against its closed form with each solver, the
//! sparse Jacobian against central differences, schedules, the zero-transition case against
//! stacked end-pose problems, and bad configs naming their keys.

use std::path::{Path, PathBuf};

use nalgebra::DMatrix;
use oxotica_problems::TaskProblem;
use oxotica_problems::config::Config;
use oxotica_problems::{Composed, ComposedProblem, ConfigError, TimeIndexedProblem, compose};
use oxotica_solvers::{Problem, Status};
use rand::rngs::StdRng;
use rand::{RngExt, SeedableRng};

fn repo(path: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..").join(path)
}

/// A trajectory config in configs/problems/ (so `../robots/` resolves), composed from text.
fn trajectory(text: &str) -> Result<ComposedProblem<TimeIndexedProblem>, ConfigError> {
    let file = repo("configs/problems/inline-test.yaml");
    compose(Config::from_str(text, &file)?, &file)?.time_indexed()
}

fn error(text: &str) -> ConfigError {
    match trajectory(text) {
        Ok(_) => panic!("config must be rejected:\n{text}"),
        Err(e) => e,
    }
}

const ROBOT: &str = "robot:\n  urdf: ../robots/kuka_lwr.urdf\n  start: [0.1, -0.2, 0.3, 1.0, -0.1, -0.6, 0.2]\n";
const START: [f64; 7] = [0.1, -0.2, 0.3, 1.0, -0.1, -0.6, 0.2];
const GOAL: [f64; 7] = [0.5, 0.3, -0.2, 0.4, 0.6, 0.1, -0.5];

fn config(problem: &str, solver: &str) -> String {
    format!("{ROBOT}problem:\n{problem}solver:\n  type: {solver}\n")
}

#[test]
fn a_linear_trajectory_matches_its_closed_form_with_every_solver() {
    // rho |x_T - g|^2 + sum_t (w / tau^2) |x_t - x_{t-1}|^2: the steps are equal, and x_T
    // balances the goal against the path length, x_T = (rho g + c x_0) / (rho + c) with
    // c = w / (tau^2 T).
    let (steps, tau, w, rho) = (20usize, 0.05, 2.0e-3, 3.0);
    let problem = format!(
        "  type: TimeIndexed\n  steps: {steps}\n  tau: {tau}\n  transition_weight: {w}\n  cost:\n    - map: JointPose\n      name: goal\n      rho: 0.0\n      params: {{nominal: {GOAL:?}}}\n      schedule:\n        - {{final: true, rho: {rho}}}\n"
    );
    let c = w / (tau * tau * steps as f64);
    // The SQP with each of its sparse QP solvers: our interior point (auto), Clarabel with its
    // QDLDL and with its faer KKT solver.
    for solver in [
        "LevenbergMarquardt",
        "Sqp",
        "Sqp\n  params: {qp_solver: clarabel}",
        "Sqp\n  params: {qp_solver: clarabel, qp_linear_solver: faer}",
        "AugmentedLagrangian",
    ] {
        let mut composed = trajectory(&config(&problem, solver)).unwrap();
        let start = composed.problem.hold_start();
        let result = composed.solver.solve(&mut composed.problem, &start);
        assert_eq!(result.status, Status::Converged, "{solver}: {result:?}");
        for t in 1..=steps {
            let state = composed.problem.state(&result.x, t);
            for j in 0..7 {
                let end = (rho * GOAL[j] + c * START[j]) / (rho + c);
                let expected = START[j] + t as f64 / steps as f64 * (end - START[j]);
                assert!((state[j] - expected).abs() < 1e-7, "{solver}: step {t} joint {j}: {} vs {expected}", state[j]);
            }
        }
    }
}

/// A problem using every row kind: task costs, an acceleration cost, collision inequalities,
/// velocity limits, an inactive constraint step and a zero-weight cost step.
const EVERY_ROW: &str = "  type: ConstrainedTimeIndexed
  steps: 6
  tau: 0.1
  transition_weight: [1, 2, 3, 4, 5, 6, 7]
  acceleration_weight: 0.01
  velocity_limits: 2.0
  cost:
    - {map: EffPos, name: reach, rho: 2.0, goal: [0.4, 0.2, 0.5], params: {frame: lwr_grasp_frame}, schedule: [{steps: [2], rho: 0.0}]}
    - {map: LookAt, name: look, rho: 0.5, goal: [0.8, 0.0, 0.3], params: {frame: lwr_grasp_frame}}
  inequality:
    - map: CollisionDistance
      name: clearance
      params: {links: [lwr_link_4, lwr_link_6], objects: [ball], margin: 0.05}
      schedule: [{from: 4, to: 5, active: false}]
";

#[test]
fn the_sparse_jacobian_matches_central_differences() {
    let text = format!(
        "{ROBOT}scene:\n  - {{name: ball, shape: {{sphere: {{radius: 0.1}}}}, pose: {{position: [0.5, 0.3, 0.6]}}}}\nproblem:\n{EVERY_ROW}solver:\n  type: Sqp\n"
    );
    let mut composed = trajectory(&text).unwrap();
    let problem = &mut composed.problem;
    let n = problem.dof();
    let mut rng = StdRng::seed_from_u64(7);
    let rows = |p: &oxotica_problems::TimeIndexedProblem| -> Vec<f64> {
        p.cost_residual().iter().chain(p.equality()).chain(p.inequality()).copied().collect()
    };
    for case in 0..10 {
        let x: Vec<f64> = problem.hold_start().iter().map(|v| v + 0.6 * (rng.random::<f64>() - 0.5)).collect();
        problem.evaluate(&x, true).unwrap();
        let [cost, equality, inequality] = problem.jacobians_as_dense();
        let analytic = DMatrix::from_fn(cost.nrows() + equality.nrows() + inequality.nrows(), n, |r, c| {
            if r < cost.nrows() {
                cost[(r, c)]
            } else if r < cost.nrows() + equality.nrows() {
                equality[(r - cost.nrows(), c)]
            } else {
                inequality[(r - cost.nrows() - equality.nrows(), c)]
            }
        });
        let h = 1e-6;
        for c in 0..n {
            let (mut plus, mut minus) = (x.clone(), x.clone());
            plus[c] += h;
            minus[c] -= h;
            problem.evaluate(&plus, false).unwrap();
            let up = rows(problem);
            problem.evaluate(&minus, false).unwrap();
            let down = rows(problem);
            for r in 0..analytic.nrows() {
                let numeric = (up[r] - down[r]) / (2.0 * h);
                let error = (numeric - analytic[(r, c)]).abs();
                assert!(
                    error < 1e-6 * (1.0 + numeric.abs()),
                    "case {case}: row {r} column {c}: {} vs {numeric}",
                    analytic[(r, c)]
                );
            }
        }
    }
    // The pattern: a step's task rows touch its own 7 columns only.
    problem.evaluate(&problem.hold_start(), true).unwrap();
    let [cost, ..] = problem.jacobians_as_dense();
    assert!((7..cost.ncols()).all(|c| cost[(0, c)] == 0.0), "step 1's first row reaches past its columns");
}

#[test]
fn schedules_set_weights_goals_and_activity_per_step() {
    let problem = "  type: TimeIndexed
  steps: 5
  transition_weight: 0.0
  cost:
    - map: JointPose
      name: posture
      rho: 4.0
      params: {nominal: [0, 0, 0, 0, 0, 0, 0]}
      schedule:
        - {from: 1, to: 2, goal: [0, 0, 0, 0, 0, 0, 0]}
        - {steps: [2, 4], rho: 9.0}
        - {from: 3, to: 5, goal: [1, 1, 1, 1, 1, 1, 1], goal_to: [3, 3, 3, 3, 3, 3, 3]}
        - {final: true, rho: 0.0}
";
    let mut composed = trajectory(&config(problem, "LevenbergMarquardt")).unwrap();
    let p = &mut composed.problem;
    let id = p.task_id("posture").unwrap();
    let weights: Vec<f64> = (1..=5).map(|t| p.rho_at(id, t)).collect();
    assert_eq!(weights, [4.0, 9.0, 4.0, 9.0, 0.0]);
    // With no transition rows, step t's 7 rows are sqrt(rho_t) (x_0 - g_t).
    p.evaluate(&p.hold_start(), false).unwrap();
    let goals = [0.0, 0.0, 1.0, 2.0, 3.0];
    for t in 0..5 {
        for (j, start) in START.iter().enumerate() {
            let expected = weights[t].sqrt() * (start - goals[t]);
            assert!((p.cost_residual()[7 * t + j] - expected).abs() < 1e-12, "step {}", t + 1);
        }
    }
    // Changed between solves, per step.
    p.set_rho_at("posture", 5, 1.0).unwrap();
    assert_eq!(p.rho_at(id, 5), 1.0);
    assert!(p.set_rho_at("posture", 6, 1.0).is_err(), "step 6 of 5");
    assert!(p.set_rho_at("posture", 0, 1.0).is_err(), "steps count from 1");
}

/// A cost task enters the sparse pattern only at the steps that weigh it (a reach weighted at
/// the final step adds no entries elsewhere); a schedule changed between solves rebuilds the
/// pattern, and the next solve is the one a config with that schedule gives.
#[test]
fn the_cost_pattern_holds_a_task_only_where_it_is_weighed_and_follows_schedule_changes() {
    let schedule = |extra: &str| {
        format!(
            "  type: TimeIndexed\n  steps: 4\n  transition_weight: 1.0e-3\n  cost:\n    - map: JointPose\n      name: posture\n      rho: 0.0\n      params: {{nominal: {GOAL:?}}}\n      schedule:\n        - {{final: true, rho: 1.0}}\n{extra}"
        )
    };
    let entries = |p: &oxotica_problems::TimeIndexedProblem| match p.jacobians() {
        oxotica_solvers::Jacobians::Sparse(sparse) => sparse.cost.row_indices.len(),
        _ => panic!("a time-indexed problem has sparse Jacobians"),
    };
    // The transition: 7 rows a step, on x_t and (after the first) x_{t-1}; the posture: 7 x 7.
    let transition = 7 + 3 * 14;
    let mut composed = trajectory(&config(&schedule(""), "LevenbergMarquardt")).unwrap();
    let start = composed.problem.hold_start();
    composed.problem.evaluate(&start, true).unwrap();
    assert_eq!(entries(&composed.problem), transition + 49, "weighted at the final step only");
    composed.problem.set_rho_at("posture", 2, 0.5).unwrap();
    composed.problem.evaluate(&start, true).unwrap();
    assert_eq!(entries(&composed.problem), transition + 2 * 49, "and at step 2");
    let changed = composed.solver.solve(&mut composed.problem, &start);
    let mut configured =
        trajectory(&config(&schedule("        - {steps: [2], rho: 0.5}\n"), "LevenbergMarquardt")).unwrap();
    let expected = configured.solver.solve(&mut configured.problem, &start);
    assert_eq!(changed.status, Status::Converged, "{changed:?}");
    assert_eq!(changed.x, expected.x, "a schedule set between solves solves as the configured one");
    // Back to the final step alone: the pattern shrinks again.
    composed.problem.set_rho_at("posture", 2, 0.0).unwrap();
    composed.problem.evaluate(&start, true).unwrap();
    assert_eq!(entries(&composed.problem), transition + 49);
}

#[test]
fn with_no_transition_cost_each_step_solves_its_own_end_pose_problem() {
    let targets = [[0.45, 0.1, 0.55], [0.5, -0.1, 0.5], [0.4, 0.2, 0.6]];
    let schedule: String =
        targets.iter().enumerate().map(|(k, g)| format!("        - {{steps: [{}], goal: {g:?}}}\n", k + 1)).collect();
    let costs = format!(
        "  cost:\n    - map: EffPos\n      name: reach\n      goal: [0.5, 0.0, 0.5]\n      params: {{frame: lwr_grasp_frame}}\n      schedule:\n{schedule}    - {{map: JointPose, name: near, rho: 0.01, params: {{nominal: {START:?}}}}}\n"
    );
    let mut composed = trajectory(&config(
        &format!("  type: BoundedTimeIndexed\n  steps: 3\n  transition_weight: 0.0\n{costs}"),
        "LevenbergMarquardt",
    ))
    .unwrap();
    let start = composed.problem.hold_start();
    let result = composed.solver.solve(&mut composed.problem, &start);
    assert_eq!(result.status, Status::Converged, "{result:?}");
    let file = repo("configs/problems/inline-test.yaml");
    for (k, target) in targets.iter().enumerate() {
        let text = config(
            &format!(
                "  type: BoundedEndPose\n  cost:\n    - {{map: EffPos, name: reach, goal: {target:?}, params: {{frame: lwr_grasp_frame}}}}\n    - {{map: JointPose, name: near, rho: 0.01, params: {{nominal: {START:?}}}}}\n"
            ),
            "LevenbergMarquardt",
        );
        let mut single = compose(Config::from_str(&text, &file).unwrap(), &file).and_then(Composed::end_pose).unwrap();
        let alone = single.solver.solve(&mut single.problem, &START);
        assert_eq!(alone.status, Status::Converged);
        let step = composed.problem.state(&result.x, k + 1);
        for (j, (a, b)) in step.iter().zip(&alone.x).enumerate() {
            assert!((a - b).abs() < 1e-6, "step {}: joint {j}: {a} vs {b}", k + 1);
        }
    }
}

#[test]
fn bad_trajectory_configs_name_their_key() {
    let task = "  cost:\n    - {map: JointPose, name: posture, params: {nominal: [0, 0, 0, 0, 0, 0, 0]}";
    let cases: &[(&str, &str, &str)] = &[
        ("  type: TimeIndexed\n", "problem.steps", "needs steps"),
        ("  type: TimeIndexed\n  steps: 0\n", "problem.steps", "at least 1"),
        ("  type: TimeIndexed\n  steps: 100000\n", "problem.steps", "at most"),
        ("  type: TimeIndexed\n  steps: 5\n  tau: -1\n", "problem.tau", "positive"),
        (
            "  type: TimeIndexed\n  steps: 5\n  transition_weight: [1, 2]\n",
            "problem.transition_weight",
            "2 weights for 7 joints",
        ),
        ("  type: TimeIndexed\n  steps: 5\n  acceleration_weight: -1\n", "problem.acceleration_weight", ">= 0"),
        (
            "  type: BoundedTimeIndexed\n  steps: 5\n  velocity_limits: 1\n",
            "problem.velocity_limits",
            "ConstrainedTimeIndexed",
        ),
        ("  type: ConstrainedTimeIndexed\n  steps: 5\n  velocity_limits: 0\n", "problem.velocity_limits", "positive"),
        ("  type: TimeIndexed\n  steps: 5\n  tau: 1e-300\n", "problem.tau", "at least 0.000001 s"),
    ];
    let e = error(&config(&format!("  type: TimeIndexed\n  steps: 5\n{task}, rho: -2}}\n"), "LevenbergMarquardt"));
    assert_eq!(e.path, "problem.cost[0].rho", "{e}");
    assert!(e.message.contains("a weight >= 0, got -2"), "{e}");
    for (head, path, message) in cases {
        let e = error(&config(&format!("{head}{task}}}\n"), "LevenbergMarquardt"));
        assert_eq!(e.path, *path, "{e}");
        assert!(e.message.contains(message), "{e}");
    }
    let schedules: &[(&str, &str, &str)] = &[
        ("{to: 9}", "problem.cost[0].schedule[0].to", "outside the trajectory's 1 to 5"),
        ("{from: 4, to: 2}", "problem.cost[0].schedule[0].to", "before from"),
        ("{steps: [0]}", "problem.cost[0].schedule[0].steps", "outside"),
        ("{steps: [1], final: true}", "problem.cost[0].schedule[0]", "one way"),
        ("{final: true, rho: -1}", "problem.cost[0].schedule[0].rho", ">= 0"),
        ("{final: true, goal: [1, 2]}", "problem.cost[0].schedule[0].goal", "7"),
        ("{final: true, goal_to: [1, 2, 3, 4, 5, 6, 7]}", "problem.cost[0].schedule[0].goal_to", "needs goal"),
        ("{steps: [2], goal: [1, 2, 3, 4, 5, 6, 7]}", "problem.cost[0].schedule", "step 1 has no goal"),
        ("{final: true}", "problem.cost[0].schedule[0]", "sets nothing"),
    ];
    for (entry, path, message) in schedules {
        let e = error(&config(
            &format!("  type: TimeIndexed\n  steps: 5\n{task}, schedule: [{entry}]}}\n"),
            "LevenbergMarquardt",
        ));
        assert_eq!(e.path, *path, "{entry}: {e}");
        assert!(e.message.contains(message), "{entry}: {e}");
    }
    // A constraint has no weight; trajectory keys and schedules have no place in an end-pose problem.
    let file = repo("configs/problems/inline-test.yaml");
    let end_pose = |text: &str| {
        // (A key of the other kind of type is refused when the text is read.)
        Config::from_str(text, &file)
            .and_then(|c| compose(c, &file))
            .and_then(Composed::end_pose)
            .err()
            .expect("rejected")
    };
    let e = error(&config(
        "  type: ConstrainedTimeIndexed\n  steps: 5\n  inequality:\n    - {map: JointLimit, schedule: [{final: true, rho: 2}]}\n",
        "Sqp",
    ));
    assert_eq!(e.path, "problem.inequality[0].schedule[0].rho", "{e}");
    let e = end_pose(&config(&format!("  type: BoundedEndPose\n  steps: 5\n{task}}}\n"), "LevenbergMarquardt"));
    assert_eq!(e.path, "problem.steps", "{e}");
    let e = end_pose(&config(
        &format!("  type: BoundedEndPose\n{task}, schedule: [{{final: true}}]}}\n"),
        "LevenbergMarquardt",
    ));
    assert_eq!(e.path, "problem.cost[0].schedule", "{e}");
    // A trajectory config is refused where an end-pose problem is expected, naming its type.
    let e = end_pose(&config(&format!("  type: TimeIndexed\n  steps: 5\n{task}}}\n"), "LevenbergMarquardt"));
    assert_eq!(e.path, "problem.type", "{e}");
    // The SQP's dense-only settings on a sparse problem.
    let e = error(&format!(
        "{ROBOT}problem:\n  type: TimeIndexed\n  steps: 5\n{task}}}\nsolver:\n  type: Sqp\n  params: {{qp_solver: dense}}\n"
    ));
    assert_eq!(e.path, "solver.type", "{e}");
    assert!(e.message.contains("qp_solver"), "{e}");
}

#[test]
fn clarabel_and_the_interior_point_reach_the_same_constrained_trajectory() {
    // The spraying stroke: the cone inequality active along the stroke. The posts reach: 2 400
    // collision and 700 velocity-limit rows, of which our interior point starts each QP from
    // the few its last step brought near and adds those its step violates (Clarabel takes
    // every screened row).
    for (file, params) in [
        ("configs/problems/spray_stroke_trajectory.yaml", "max_iterations: 50"),
        ("configs/problems/lwr_posts_trajectory.yaml", "relaxed_start: true, relaxed_tolerance: 1.0e-4"),
    ] {
        let file = repo(file);
        let mut answers = Vec::new();
        for qp_solver in ["interior_point", "clarabel"] {
            let mut config = Config::from_file(&file).unwrap();
            config.solver.params = serde_yaml_ng::from_str(&format!("{{{params}, qp_solver: {qp_solver}}}")).unwrap();
            let Composed::TimeIndexed(mut composed) = compose(config, &file).unwrap() else { panic!("a trajectory") };
            let start = composed.problem.hold_start();
            let result = composed.solver.solve(&mut composed.problem, &start);
            assert_eq!(result.status, Status::Converged, "{qp_solver}: {result:?}");
            assert!(result.max_violation <= 1e-6 && result.qp_iterations > 0, "{qp_solver}: {result:?}");
            answers.push(result);
        }
        let (ours, clarabel) = (&answers[0], &answers[1]);
        assert!(
            (ours.cost - clarabel.cost).abs() <= 1e-6 * clarabel.cost,
            "{file:?}: {} vs {}",
            ours.cost,
            clarabel.cost
        );
        let gap = ours.x.iter().zip(&clarabel.x).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
        assert!(gap < 1e-3, "{file:?}: the trajectories differ by {gap} rad");
    }
}

#[test]
fn a_map_that_reads_the_policy_loops_last_solutions_is_refused_in_a_trajectory() {
    // MotionSmooth differences x against the loop's last solutions; a trajectory has none (its
    // steps' neighbours are the transition costs), so it must not silently see the start there.
    let e = error(&config(
        "  type: TimeIndexed\n  steps: 5\n  cost:\n    - {map: JointPose, name: goal, params: {nominal: [0, 0, 0, 0, 0, 0, 0]}}\n    - {map: MotionSmooth, name: smooth, params: {weights: [1, 0, 0]}}\n",
        "LevenbergMarquardt",
    ));
    assert_eq!(e.path, "problem.cost[1].map", "{e}");
    assert!(e.message.contains("smooth") && e.message.contains("transition_weight"), "{e}");
    // The end-pose problem takes it (the policy loop pushes its solutions).
    let file = repo("configs/problems/inline-test.yaml");
    let text = config(
        "  type: BoundedEndPose\n  cost:\n    - {map: MotionSmooth, params: {weights: [1, 0, 0]}}\n",
        "LevenbergMarquardt",
    );
    assert!(compose(Config::from_str(&text, &file).unwrap(), &file).and_then(Composed::end_pose).is_ok());
    // A trajectory's step is tau: dt, the loop's period, is an error there, not ignored.
    let e = error(&config(
        "  type: TimeIndexed\n  steps: 5\n  dt: 0.01\n  cost:\n    - {map: JointPose, params: {nominal: [0, 0, 0, 0, 0, 0, 0]}}\n",
        "LevenbergMarquardt",
    ));
    assert_eq!(e.path, "problem.dt", "{e}");
}

#[test]
fn a_trajectory_too_large_for_memory_is_an_error_before_it_allocates() {
    // 300 avoidance rows at each of 10 000 steps: 21 M Jacobian entries, past the sparse limit;
    // it aborted on a 1.7 GB allocation in `check` before.
    let history: Vec<String> = (0..300).map(|k| format!("[1.5, {}, 1.0]", k as f64 * 0.01)).collect();
    let text = config(
        &format!(
            "  type: ConstrainedTimeIndexed\n  steps: 10000\n  history: [{}]\n  cost:\n    - {{map: JointPose, params: {{nominal: {START:?}}}}}\n  inequality:\n    - {{map: AvoidLookAtSphere, params: {{frame: lwr_spray_nozzle, radius: 0.01}}}}\n",
            history.join(", ")
        ),
        "Sqp",
    );
    let e = error(&text);
    assert!(e.message.contains("sparse Jacobians would hold more than"), "{e}");
}

/// The fastest joint speed of a solved trajectory over each joint's limit (> 1: too fast).
fn worst_speed_ratio(composed: &mut ComposedProblem<TimeIndexedProblem>, limits: &[f64]) -> f64 {
    let start = composed.problem.hold_start();
    let result = composed.solver.solve(&mut composed.problem, &start);
    assert_eq!(result.status, Status::Converged, "{result:?}");
    let (steps, tau) = (composed.problem.settings().steps, composed.problem.settings().tau);
    let mut worst = 0.0f64;
    let mut previous = START.to_vec();
    for t in 1..=steps {
        let state = composed.problem.state(&result.x, t).to_vec();
        for j in 0..7 {
            worst = worst.max((state[j] - previous[j]).abs() / tau / limits[j]);
        }
        previous = state;
    }
    worst
}

#[test]
fn a_constrained_trajectory_keeps_the_urdfs_speed_limits_unless_told_otherwise() {
    // Reaching GOAL in 4 steps of 50 ms takes up to 0.7 rad / 0.2 s = 3.5 rad/s; the LWR's
    // URDF allows 1.9 to 3.6 rad/s.
    let problem = |limits: &str| {
        format!(
            "  type: ConstrainedTimeIndexed\n  steps: 4\n  tau: 0.05\n  transition_weight: 1.0e-4\n{limits}  cost:\n    - {{map: JointPose, name: goal, rho: 0.0, params: {{nominal: {GOAL:?}}}, schedule: [{{final: true, rho: 100.0}}]}}\n"
        )
    };
    let mut default = trajectory(&config(&problem(""), "Sqp")).unwrap();
    let urdf = default.problem.kinematics().robot().velocity_limits();
    assert_eq!(default.problem.settings().velocity_limits.as_deref(), Some(&urdf[..]));
    assert!(worst_speed_ratio(&mut default, &urdf) < 1.0 + 1e-6);
    let named = trajectory(&config(&problem("  velocity_limits: urdf\n"), "Sqp")).unwrap();
    assert_eq!(named.problem.settings().velocity_limits.as_deref(), Some(&urdf[..]));
    // `none` lifts them, and the motion is then faster than the URDF allows (what the default
    // used to do silently).
    let mut off = trajectory(&config(&problem("  velocity_limits: none\n"), "Sqp")).unwrap();
    assert_eq!(off.problem.settings().velocity_limits, None);
    assert!(worst_speed_ratio(&mut off, &urdf) > 1.2);
    // Given limits override the URDF's, .inf leaving a joint free.
    let given = trajectory(&config(&problem("  velocity_limits: [1, 1, 1, 1, 1, 1, .inf]\n"), "Sqp")).unwrap();
    assert_eq!(given.problem.settings().limited_joints(), 6);
    let e = error(&config(&problem("  velocity_limits: fast\n"), "Sqp"));
    assert_eq!(e.path, "problem.velocity_limits", "{e}");
    assert!(e.message.contains("`urdf` (the default) or `none`"), "{e}");
    // The other types have no linear rows: the URDF's limits are not theirs to keep.
    let bounded = problem("").replace("ConstrainedTimeIndexed", "BoundedTimeIndexed");
    assert_eq!(trajectory(&config(&bounded, "LevenbergMarquardt")).unwrap().problem.settings().velocity_limits, None);
}

#[test]
fn a_solve_starts_along_a_straight_line_a_file_or_a_planned_path() {
    let problem = |initial: &str| {
        format!(
            "  type: BoundedTimeIndexed\n  steps: 4\n{initial}  cost:\n    - {{map: JointPose, name: goal, rho: 0.0, params: {{nominal: {GOAL:?}}}, schedule: [{{final: true, rho: 10.0}}]}}\n"
        )
    };
    // Held: the start at every step (the default, as before).
    let held = trajectory(&config(&problem(""), "LevenbergMarquardt")).unwrap();
    assert_eq!(held.problem.initial_trajectory(), held.problem.hold_start());
    // Straight: x_t = start + t / T (goal - start).
    let straight =
        trajectory(&config(&problem(&format!("  initial: {{straight: {GOAL:?}}}\n")), "LevenbergMarquardt")).unwrap();
    let x = straight.problem.initial_trajectory();
    for t in 1..=4 {
        for j in 0..7 {
            let expected = START[j] + t as f64 / 4.0 * (GOAL[j] - START[j]);
            assert!((x[(t - 1) * 7 + j] - expected).abs() < 1e-12, "step {t} joint {j}");
        }
    }
    // A file: columns by name, in any order; resampled by arc length from the start.
    let csv = std::env::temp_dir().join(format!("oxotica-initial-{}.csv", std::process::id()));
    let names = ["lwr_a7", "lwr_a6", "lwr_a5", "lwr_a4", "lwr_a3", "lwr_a2", "lwr_a1"];
    let reversed: Vec<String> = GOAL.iter().rev().map(|v| v.to_string()).collect();
    std::fs::write(&csv, format!("time_s,{}\n1.0,{}\n", names.join(","), reversed.join(","))).unwrap();
    let from_file =
        trajectory(&config(&problem(&format!("  initial: {{file: {}}}\n", csv.display())), "LevenbergMarquardt"))
            .unwrap();
    assert_eq!(from_file.problem.initial_trajectory(), x, "the same line as straight");
    std::fs::write(&csv, "time_s,lwr_a1\n0.0,1.0\n").unwrap();
    let e = error(&config(&problem(&format!("  initial: {{file: {}}}\n", csv.display())), "LevenbergMarquardt"));
    assert!(e.path == "problem.initial.file" && e.message.contains("no column for joint 'lwr_a2'"), "{e}");
    std::fs::remove_file(&csv).unwrap();
    let e = error(&config(&problem("  initial: warm\n"), "LevenbergMarquardt"));
    assert!(e.path == "problem.initial" && e.message.contains("'warm'"), "{e}");
    let e = error(&config(&problem("  initial: {straight: [1, 2]}\n"), "LevenbergMarquardt"));
    assert!(e.path == "problem.initial" && e.message.contains("2 values for 7 joints"), "{e}");
}

#[test]
fn plan_then_optimise_starts_on_the_planners_path_and_converges_clear_of_the_posts() {
    let file = repo("configs/problems/lwr_posts_plan_then_optimise.yaml");
    let mut composed = oxotica_problems::load(&file).and_then(Composed::time_indexed).unwrap();
    let initial = composed.problem.initial_trajectory();
    // The planned path ends at the planning config's goal; its states are collision-free, so
    // the start of the solve already meets the clearance at every step.
    let last = &initial[initial.len() - 7..];
    let goal = [1.2, 0.9, -1.1, 1.8, 0.8, -1.6, 0.0];
    assert!(last.iter().zip(goal).all(|(a, b)| (a - b).abs() < 1e-9), "{last:?}");
    composed.problem.evaluate(&initial, false).unwrap();
    assert!(composed.problem.max_violation() <= 1e-9, "{}", composed.problem.max_violation());
    let result = composed.solver.solve(&mut composed.problem, &initial);
    assert_eq!(result.status, Status::Converged, "{result:?}");
    assert!(result.max_violation <= 1e-6);
    let worst = composed.problem.worst_between_steps(&result.x, 10).unwrap();
    assert!(worst <= 5e-3, "a clearance row reaches {worst} between the steps");
}
