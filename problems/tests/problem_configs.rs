//! Problems from YAML: every bad-config case gives its specific error (file, YAML path, what
//! was expected), and the bundled configs solve with both solvers where both apply.

use std::path::{Path, PathBuf};

use oxotica_problems::config::Config;
use oxotica_problems::{ConfigError, TaskProblem, compose};
use oxotica_solvers::{Problem, Status};

fn repo(path: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..").join(path)
}

/// A config in configs/problems/ (so `../robots/` resolves), composed from text.
fn compose_text(
    text: &str,
) -> Result<oxotica_problems::ComposedProblem<oxotica_problems::EndPoseProblem>, ConfigError> {
    let file = repo("configs/problems/inline-test.yaml");
    let config = Config::from_str(text, &file)?;
    compose(config, &file).and_then(oxotica_problems::Composed::end_pose)
}

fn error(text: &str) -> ConfigError {
    match compose_text(text) {
        Ok(_) => panic!("config must be rejected:\n{text}"),
        Err(e) => e,
    }
}

const ROBOT: &str = "robot:\n  urdf: ../robots/kuka_lwr.urdf\n";
const SOLVER: &str = "solver:\n  type: LevenbergMarquardt\n";

fn with_problem(problem: &str) -> String {
    format!("{ROBOT}problem:\n{problem}{SOLVER}")
}

const REACH: &str = "  type: BoundedEndPose\n  cost:\n    - {map: EffPos, name: reach, goal: [0.4, 0.1, 0.6], params: {frame: lwr_grasp_frame}}\n";

#[test]
fn a_valid_inline_config_composes() {
    let composed = compose_text(&with_problem(REACH)).unwrap();
    assert_eq!(composed.solver_name, "LevenbergMarquardt");
    assert_eq!(composed.problem.tasks().len(), 1);
}

#[test]
fn unknown_top_level_key() {
    let e = error(&format!("{}extra: 1\n", with_problem(REACH)));
    assert!(e.message.contains("unknown field `extra`") && e.message.contains("robot"), "{e}");
    assert!(e.to_string().contains("inline-test.yaml"), "names the file: {e}");
}

#[test]
fn unknown_key_in_map_params_names_its_yaml_path() {
    let e = error(&with_problem(
        "  type: BoundedEndPose\n  cost:\n    - {map: EffPos, params: {frame: lwr_grasp_frame}}\n    - {map: LookAt, params: {frme: lwr_flange}}\n",
    ));
    assert_eq!(e.path, "problem.cost[1].params.frme");
    assert!(e.message.contains("expected one of") && e.message.contains("`frame`"), "{e}");
}

#[test]
fn unknown_map_lists_the_registered_ones() {
    let e = error(&with_problem("  type: BoundedEndPose\n  cost:\n    - {map: EffPoz}\n"));
    assert_eq!(e.path, "problem.cost[0].map");
    assert!(e.message.contains("EffPoz") && e.message.contains("EffPos") && e.message.contains("LookAt"), "{e}");
}

#[test]
fn unknown_solver_lists_the_registered_ones() {
    let e = error(&format!("{ROBOT}problem:\n{REACH}solver:\n  type: Ipopt\n"));
    assert_eq!(e.path, "solver.type");
    assert!(e.message.contains("LevenbergMarquardt") && e.message.contains("Sqp"), "{e}");
}

#[test]
fn bad_solver_param() {
    let e = error(&format!(
        "{ROBOT}problem:\n{REACH}solver:\n  type: LevenbergMarquardt\n  params: {{max_iteration: 3}}\n"
    ));
    assert_eq!(e.path, "solver.params.max_iteration");
}

#[test]
fn missing_config_and_missing_urdf() {
    let e = oxotica_problems::load(Path::new("/no/such/config.yaml"))
        .and_then(oxotica_problems::Composed::end_pose)
        .err()
        .unwrap();
    assert!(e.to_string().contains("/no/such/config.yaml") && e.message.contains("cannot read"), "{e}");
    let e = error(&format!("robot:\n  urdf: ../robots/nope.urdf\nproblem:\n{REACH}{SOLVER}"));
    assert_eq!(e.path, "robot.urdf");
    assert!(e.message.contains("nope.urdf"), "{e}");
}

#[test]
fn wrong_number_of_start_values() {
    let e = error(&format!("{ROBOT}  start: [0, 0, 0]\nproblem:\n{REACH}{SOLVER}"));
    assert_eq!(e.path, "robot.start");
    assert!(e.message.contains("3 values") && e.message.contains("7 joints"), "{e}");
}

#[test]
fn unknown_controlled_joint() {
    let e = error(&format!("{ROBOT}  joints: [lwr_a1, lwr_a9]\nproblem:\n{REACH}{SOLVER}"));
    assert_eq!(e.path, "robot.joints");
    assert!(e.message.contains("lwr_a9"), "{e}");
}

#[test]
fn goal_of_the_wrong_shape() {
    let e = error(&with_problem(
        "  type: BoundedEndPose\n  cost:\n    - {map: EffPos, goal: [1, 2], params: {frame: lwr_flange}}\n",
    ));
    assert_eq!(e.path, "problem.cost[0].goal");
    assert!(e.message.contains("3 values"), "{e}");
    let e = error(&with_problem(
        "  type: BoundedEndPose\n  cost:\n    - {map: EffPos, goal: {position: [1, 2, 3], rpy: [0, 0, 0], quaternion: [0, 0, 0, 1]}, params: {frame: lwr_flange}}\n",
    ));
    assert!(e.message.contains("not both"), "{e}");
}

#[test]
fn non_positive_weight() {
    let e = error(&with_problem(
        "  type: BoundedEndPose\n  cost:\n    - {map: EffPos, rho: -1, params: {frame: lwr_flange}}\n",
    ));
    assert_eq!(e.path, "problem.cost[0].rho");
}

#[test]
fn constraints_need_the_end_pose_type() {
    let e = error(&with_problem(
        "  type: BoundedEndPose\n  cost:\n    - {map: EffPos, params: {frame: lwr_flange}}\n  inequality:\n    - {map: JointLimit}\n",
    ));
    assert_eq!(e.path, "problem.inequality");
    assert!(e.message.contains("EndPose"), "{e}");
}

#[test]
fn a_solver_that_cannot_take_the_problem_names_the_one_that_can() {
    let e = error(&with_problem(
        "  type: EndPose\n  cost:\n    - {map: EffPos, params: {frame: lwr_flange}}\n  inequality:\n    - {map: JointLimit}\n",
    ));
    assert_eq!(e.path, "solver.type");
    assert!(e.message.contains("Sqp"), "{e}");
}

#[test]
fn duplicate_task_names() {
    let e = error(&with_problem(
        "  type: BoundedEndPose\n  cost:\n    - {map: EffPos, params: {frame: lwr_flange}}\n    - {map: EffPos, params: {frame: lwr_link_4}}\n",
    ));
    assert_eq!(e.path, "problem.cost[1].name");
}

#[test]
fn unknown_problem_type_and_empty_problem() {
    let e = error(&with_problem("  type: Trajectory\n  cost: []\n"));
    assert_eq!(e.path, "problem.type");
    assert!(e.message.contains("EndPose"), "{e}");
    let e = error(&with_problem("  type: EndPose\n"));
    assert_eq!(e.path, "problem");
}

#[test]
fn bad_scene_objects() {
    let e = error(&format!(
        "{ROBOT}scene:\n  - {{name: ball, shape: {{sphere: {{radius: -1}}}}}}\nproblem:\n{REACH}{SOLVER}"
    ));
    assert_eq!(e.path, "scene[0].shape");
    let e =
        error(&format!("{ROBOT}scene:\n  - {{name: ball, shape: {{cone: {{radius: 1}}}}}}\nproblem:\n{REACH}{SOLVER}"));
    assert!(e.message.contains("cone") && e.message.contains("sphere"), "{e}");
    let e = error(&format!("{ROBOT}scene:\n  - {{name: a}}\n  - {{name: a}}\nproblem:\n{REACH}{SOLVER}"));
    assert_eq!(e.path, "scene[1].name");
    let e = error(&with_problem(
        "  type: EndPose\n  inequality:\n    - {map: CollisionDistance, params: {objects: [table]}}\n",
    ));
    assert_eq!(e.path, "problem.inequality[0].params");
    assert!(e.message.contains("table"), "{e}");
}

#[test]
fn yaml_syntax_errors_give_a_location() {
    let e = error("robot: [\n");
    assert!(e.message.contains("line"), "{e}");
}

#[test]
fn every_bundled_config_solves() {
    let mut files: Vec<PathBuf> = std::fs::read_dir(repo("configs/problems"))
        .unwrap()
        .map(|entry| entry.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "yaml"))
        .collect();
    files.sort();
    assert!(files.len() >= 6, "{files:?}");
    for file in files {
        let name = file.display().to_string();
        let mut composed = match oxotica_problems::load(&file).unwrap() {
            oxotica_problems::Composed::EndPose(composed) => *composed,
            oxotica_problems::Composed::TimeIndexed(mut composed) => {
                // A trajectory: solved from its initial trajectory (the start held at every
                // step unless `initial` says otherwise), its constraints met at the steps and,
                // sampled ten times finer, between them (within 5 mm).
                let start = composed.problem.initial_trajectory();
                let result = composed.solver.solve(&mut composed.problem, &start);
                assert_eq!(result.status, Status::Converged, "{name}: {result:?}");
                assert!(result.max_violation <= 1e-6, "{name}: {result:?}");
                let worst = composed.problem.worst_between_steps(&result.x, 10).unwrap();
                assert!(worst <= 5e-3, "{name}: a task inequality reaches {worst} between the steps");
                continue;
            }
            oxotica_problems::Composed::Shooting(mut composed) => {
                // A dynamics problem: FDDP converges with its gaps closed and its torque limits kept.
                use oxotica_solvers::ShootingProblem;
                let gravity = composed.problem.gravity_controls().unwrap();
                let us = vec![gravity; composed.problem.horizon()];
                let result = composed.solver.solve(&mut composed.problem, &[], &us, false);
                assert_eq!(result.status, Status::Converged, "{name}: {}", result.message);
                assert!(result.max_gap < 1e-9, "{name}: gap {}", result.max_gap);
                if let Some((lower, upper)) = composed.problem.control_bounds() {
                    for u in &result.us {
                        assert!(
                            u.iter().zip(lower.iter().zip(upper)).all(|(u, (lo, hi))| lo <= u && u <= hi),
                            "{name}"
                        );
                    }
                }
                continue;
            }
            oxotica_problems::Composed::Sampling(mut composed) => {
                // A planning problem: a path, each of its motions valid.
                use oxotica_solvers::planning::{PlanStatus, motion_valid};
                let (start, goals) = (composed.problem.start().to_vec(), composed.problem.goals().to_vec());
                let plan = composed.planner.plan(&mut composed.problem, &start, &goals);
                assert_eq!(plan.status, PlanStatus::Solved, "{name}");
                let mut scratch = oxotica_solvers::planning::MotionScratch::default();
                for w in plan.path.windows(2) {
                    assert!(motion_valid(&mut composed.problem, &w[0], &w[1], &mut scratch), "{name}: {w:?}");
                }
                continue;
            }
        };
        let start = composed.problem.start().to_vec();
        let result = composed.solver.solve(&mut composed.problem, &start);
        assert_eq!(result.status, Status::Converged, "{name}: {result:?}");
        assert!(result.max_violation <= 1e-6, "{name}: {result:?}");
        // The SQP's answer satisfies every inequality row within the tolerance.
        composed.problem.evaluate(&result.x, false).unwrap();
        assert!(composed.problem.inequality().iter().all(|&c| c <= 1e-6), "{name}");
    }
}

#[test]
fn swapping_the_solver_type_is_the_only_change() {
    for solver in ["LevenbergMarquardt", "Sqp"] {
        let file = repo("configs/problems/lwr_reach.yaml");
        let mut composed = compose(Config::from_file(&file).unwrap().with_solver(solver), &file)
            .and_then(oxotica_problems::Composed::end_pose)
            .unwrap();
        assert_eq!(composed.solver_name, solver);
        let start = composed.problem.start().to_vec();
        let result = composed.solver.solve(&mut composed.problem, &start);
        assert_eq!(result.status, Status::Converged, "{solver}");
        assert!(result.cost < 1e-12, "{solver}: {result:?}");
    }
}

fn solve_text(
    text: &str,
) -> (oxotica_solvers::SolveResult, oxotica_problems::ComposedProblem<oxotica_problems::EndPoseProblem>) {
    let mut composed = compose_text(text).unwrap();
    let start = composed.problem.start().to_vec();
    let result = composed.solver.solve(&mut composed.problem, &start);
    (result, composed)
}

#[test]
fn levenberg_marquardt_respects_joint_bounds() {
    // The nominal posture lies beyond joint 1's limit (170 deg = 2.967 rad) and joint 4's.
    let (result, composed) = solve_text(&with_problem(
        "  type: BoundedEndPose\n  cost:\n    - {map: JointPose, params: {nominal: [3.5, 0.2, 0, -2.5, 0, 0, 0]}}\n",
    ));
    let (lower, upper) = composed.problem.bounds();
    assert!(result.x.iter().zip(lower.iter().zip(upper)).all(|(x, (lo, hi))| lo <= x && x <= hi), "{result:?}");
    assert_eq!(result.x[0], upper[0], "held on the bound it pushes against");
    assert_eq!(result.x[3], lower[3]);
    assert!((result.x[1] - 0.2).abs() < 1e-9, "free joints still reach the nominal: {result:?}");
    assert_eq!(result.status, Status::Converged);
}

#[test]
fn sqp_keeps_an_active_inequality() {
    // Reach for a point 10 cm below a plane the grasp frame must stay above.
    let (result, mut composed) = solve_text(&format!(
        "{ROBOT}  start: [0, 0.3, 0, -1.2, 0, 0.6, 0]\nproblem:\n  type: EndPose\n  cost:\n    - {{map: EffPos, goal: [-0.5, 0.0, 0.5], params: {{frame: lwr_grasp_frame}}}}\n  inequality:\n    - {{map: PointToPlane, params: {{frame: lwr_grasp_frame, point: [0, 0, 0.6], normal: [0, 0, -1]}}}}\nsolver:\n  type: Sqp\n"
    ));
    assert_eq!(result.status, Status::Converged, "{result:?}");
    composed.problem.evaluate(&result.x, false).unwrap();
    let height_below_plane = composed.problem.inequality()[0];
    assert!(height_below_plane <= 1e-6 && height_below_plane > -1e-4, "active: {height_below_plane}");
    assert!((result.cost - 0.01).abs() < 1e-4, "the closest feasible point is 10 cm from the goal: {result:?}");
}

#[test]
fn an_unreachable_target_is_reported_not_hidden() {
    let text = "  type: BoundedEndPose\n  cost:\n    - {map: EffPos, goal: [3.0, 0.0, 0.5], params: {frame: lwr_grasp_frame}}\n";
    let (result, _) = solve_text(&with_problem(text));
    // The arm stretches towards the target: a least-squares minimum, well short of it.
    assert!(result.cost > 1.0, "{result:?}");
    assert!(matches!(result.status, Status::Converged | Status::IterationLimit), "{result:?}");
    let (sqp, _) = solve_text(&format!("{ROBOT}problem:\n{text}solver:\n  type: Sqp\n"));
    assert!(sqp.cost > 1.0 && sqp.status != Status::NumericalFailure, "{sqp:?}");
}

#[test]
fn an_infeasible_constraint_set_ends_infeasible() {
    // The grasp frame above z = 0.8 and below z = 0.5 at once.
    let (result, _) = solve_text(&format!(
        "{ROBOT}problem:\n  type: EndPose\n  cost:\n    - {{map: EffPos, goal: [0.4, 0.0, 0.6], params: {{frame: lwr_grasp_frame}}}}\n  inequality:\n    - {{map: PointToPlane, name: above, params: {{frame: lwr_grasp_frame, point: [0, 0, 0.8], normal: [0, 0, -1]}}}}\n    - {{map: PointToPlane, name: below, params: {{frame: lwr_grasp_frame, point: [0, 0, 0.5], normal: [0, 0, 1]}}}}\nsolver:\n  type: Sqp\n"
    ));
    assert_eq!(result.status, Status::Infeasible, "{result:?}");
    assert!(result.max_violation > 0.1);
}

#[test]
fn sqp_relaxed_start_skips_the_qps_when_the_cost_optimum_is_feasible_and_not_otherwise() {
    let problem = |relaxed: bool, plane_z: f64| {
        format!(
            "{ROBOT}  start: [0, 0.3, 0, -1.2, 0, 0.6, 0]\nproblem:\n  type: EndPose\n  cost:\n    - {{map: EffPos, goal: [-0.5, 0.0, 0.5], params: {{frame: lwr_grasp_frame}}}}\n  inequality:\n    - {{map: PointToPlane, params: {{frame: lwr_grasp_frame, point: [0, 0, {plane_z}], normal: [0, 0, -1]}}}}\nsolver:\n  type: Sqp\n  params: {{relaxed_start: {relaxed}}}\n"
        )
    };
    // Plane below the goal: inactive, the cost's own optimum is the answer.
    let (plain, _) = solve_text(&problem(false, 0.3));
    let (relaxed, _) = solve_text(&problem(true, 0.3));
    assert_eq!((plain.status, relaxed.status), (Status::Converged, Status::Converged));
    assert!(plain.cost < 1e-12 && relaxed.cost < 1e-12, "{plain:?} {relaxed:?}");
    // Plane above the goal: active, the SQP has to run from the relaxed answer.
    let (active, mut composed) = solve_text(&problem(true, 0.6));
    assert_eq!(active.status, Status::Converged, "{active:?}");
    composed.problem.evaluate(&active.x, false).unwrap();
    assert!(composed.problem.inequality()[0].abs() < 1e-4 && (active.cost - 0.01).abs() < 1e-4, "{active:?}");
}

#[test]
fn composition_finds_the_built_in_maps_without_any_set_up_call() {
    // Nothing in this test binary references oxotica-task-maps: compose links it itself.
    let composed = compose_text(&with_problem(REACH)).unwrap();
    assert_eq!(composed.problem.tasks()[0].map_name(), "EffPos");
    assert!(oxotica_core::TaskMapPlugin::all().len() >= 14);
}

#[test]
fn a_goal_whose_square_overflows_is_refused_naming_the_task() {
    // f64::MAX would make EffPos's cost infinite while every value looks finite.
    let mut composed = compose_text(&with_problem(REACH)).unwrap();
    let e = composed.problem.set_goal("reach", oxotica_core::Goal::Values(&[0.4, f64::MAX, 0.6])).unwrap_err();
    let e = e.to_string();
    assert!(e.contains("'reach'") && e.contains("overflows"), "{e}");
    // Nothing changed: the problem still evaluates to a finite cost.
    let start = composed.problem.start().to_vec();
    composed.problem.evaluate(&start, false).unwrap();
    assert!(composed.problem.cost().is_finite());
    // The same number in a config's goal names the key.
    let e = compose_text(&with_problem(&REACH.replace("0.1, 0.6", "1e300, 0.6"))).err().expect("refused");
    assert!(e.path == "problem.cost[0].goal" && e.message.contains("overflows"), "{e}");
    let e =
        compose_text(&format!("{}scene:\n  - {{name: far, pose: {{position: [1e300, 0, 0]}}}}\n", with_problem(REACH)));
    let e = e.err().expect("refused");
    assert!(e.path == "scene[0].pose" && e.message.contains("overflows"), "{e}");
}

#[test]
fn a_solve_says_why_it_stopped() {
    let (result, _) = solve_text(&with_problem(REACH));
    assert_eq!(result.status, Status::Converged);
    assert!(result.reason.contains("tolerance"), "{result:?}");
}

#[test]
fn a_start_outside_the_limits_or_no_joint_at_all_is_refused() {
    let outside = format!("{ROBOT}  start: [0, 0, 0, 2.5, 0, 0, 0]\nproblem:\n{REACH}{SOLVER}");
    let e = error(&outside);
    assert!(e.path == "robot.start" && e.message.contains("lwr_a4") && e.message.contains("outside"), "{e}");
    // Unconstrained problems have no limits to be outside of.
    assert!(compose_text(&outside.replace("BoundedEndPose", "UnconstrainedEndPose")).is_ok());
    let none = format!("{ROBOT}  joints: []\nproblem:\n{REACH}{SOLVER}");
    let e = error(&none);
    assert!(e.path == "robot.start" && e.message.contains("no joint"), "{e}");
}

#[test]
fn a_held_value_for_a_controlled_joint_names_it() {
    let e = error(&format!("{ROBOT}  held: {{lwr_a2: 0.3}}\nproblem:\n{REACH}{SOLVER}"));
    assert!(e.path == "robot.held.lwr_a2" && e.message.contains("controlled"), "{e}");
}

#[test]
fn constraints_in_a_type_without_them_name_the_block() {
    let text = format!(
        "{ROBOT}problem:\n{REACH}  inequality:\n    - {{map: PointToPlane, params: {{frame: lwr_grasp_frame, point: [0, 0, 0.6], normal: [0, 0, -1]}}}}\n{SOLVER}"
    );
    let e = error(&text);
    assert!(
        e.path == "problem.inequality" && e.message.contains("BoundedEndPose") && e.message.contains("EndPose"),
        "{e}"
    );
}

#[test]
fn the_problem_block_is_typed_by_its_type_with_each_default_in_one_place() {
    use oxotica_problems::config::{DEFAULT_DT, DEFAULT_TAU, PerJoint};
    use oxotica_problems::{EndPoseConfig, EndPoseKind, ProblemKind, TimeIndexedConfig, TimeIndexedKind};
    let file = Path::new("inline.yaml");
    let parse = |problem: &str| Config::from_str(&with_problem(problem), file);
    let end_pose = parse(REACH).unwrap();
    assert_eq!(
        end_pose.problem.kind,
        ProblemKind::EndPose(EndPoseConfig { kind: EndPoseKind::Bounded, dt: DEFAULT_DT })
    );
    let trajectory = parse(&REACH.replace("BoundedEndPose", "TimeIndexed\n  steps: 7")).unwrap();
    let ProblemKind::TimeIndexed(t) = &trajectory.problem.kind else { panic!("a trajectory") };
    assert_eq!(*t, TimeIndexedConfig::new(TimeIndexedKind::Unconstrained, 7));
    assert_eq!(
        (t.tau, &t.transition_weight, &t.acceleration_weight),
        (DEFAULT_TAU, &PerJoint::All(1.0), &PerJoint::All(0.0))
    );
    // A key of the other kind of type is an error naming it, when the text is read.
    let e = parse(&REACH.replace("BoundedEndPose", "BoundedEndPose\n  tau: 0.1")).err().unwrap();
    assert_eq!(e.path, "problem.tau", "{e}");
    let e = parse(&REACH.replace("BoundedEndPose", "TimeIndexed")).err().unwrap();
    assert_eq!(e.path, "problem.steps", "{e}");
}

#[test]
fn a_goal_is_given_one_way_not_two() {
    // The entry's `goal` and the map's own goal parameter would silently compete (the later
    // one won): an error naming both.
    for (entry, key) in [
        ("{map: EffPos, goal: [0.4, 0.1, 0.6], params: {frame: lwr_grasp_frame, target: [0.5, 0, 0.5]}}", "target"),
        ("{map: EffOri, goal: [0, 0, 0, 1], params: {frame: lwr_grasp_frame, target_rpy: [0, 0, 1]}}", "target_rpy"),
        ("{map: LookAt, goal: [1, 0, 1], params: {frame: lwr_spray_nozzle, target: [1, 0, 0.5]}}", "target"),
        ("{map: JointPose, goal: [0, 0, 0, 0, 0, 0, 0], params: {nominal: [0, 0, 0, 1, 0, 0, 0]}}", "nominal"),
    ] {
        let problem = format!("  type: BoundedEndPose\n  cost:\n    - {entry}\n");
        let e = compose_text(&with_problem(&problem)).err().expect("refused");
        assert_eq!(e.path, "problem.cost[0].goal", "{e}");
        assert!(e.message.contains(&format!("params.{key}")), "{e}");
    }
    // Either way alone composes.
    assert!(compose_text(&with_problem(REACH)).is_ok());
    let in_params = "  type: BoundedEndPose\n  cost:\n    - {map: EffPos, params: {frame: lwr_grasp_frame, target: [0.5, 0, 0.5]}}\n";
    assert!(compose_text(&with_problem(in_params)).is_ok());
}
