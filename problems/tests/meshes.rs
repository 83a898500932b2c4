//! Configs with collision geometry beyond primitives: a vendor-layout robot found through its
//! package path (meshes and SRDF by `package://`), mesh scene objects, the `meshes` policy,
//! their errors, and a reach that self-collision keeps clear.

use std::path::{Path, PathBuf};

use oxotica_problems::TaskProblem;
use oxotica_problems::config::Config;
use oxotica_problems::{ComposedProblem, ConfigError, EndPoseProblem, compose};
use oxotica_solvers::{Problem, Status};

fn repo(path: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..").join(path)
}

/// A config text as if it were `tests/data/inline.yaml`.
fn compose_text(text: &str) -> Result<ComposedProblem<EndPoseProblem>, ConfigError> {
    let file = repo("tests/data/inline.yaml");
    compose(Config::from_str(text, &file)?, &file).and_then(oxotica_problems::Composed::end_pose)
}

const TOY_ARM: &str = "robot:\n  urdf: package://toy_arm_description/urdf/toy_arm.urdf\n  package_paths: [vendor]\n";

fn toy_problem(robot_extra: &str, inequality: &str) -> String {
    format!(
        "{TOY_ARM}{robot_extra}  start: [0.0, 0.5, 0.5, 0.5]\nproblem:\n  type: EndPose\n  cost:\n    - {{map: EffPos, name: reach, goal: [0.3, 0.0, 0.5], params: {{frame: tool}}}}\n  inequality:\n{inequality}solver:\n  type: Sqp\n"
    )
}

#[test]
fn a_vendor_robot_loads_from_its_package_path_and_its_meshes_are_collision_geometry() {
    let text = toy_problem(
        "  srdf: package://toy_arm_description/urdf/toy_arm.srdf\n",
        "    - {map: SelfCollision, name: self, params: {margin: 0.02}}\n",
    );
    let mut composed = compose_text(&text).unwrap();
    let start = composed.problem.start().to_vec();
    composed.problem.evaluate(&start, true).unwrap();
    // 6 non-adjacent pairs of the 5 mesh bodies, less the SRDF's 2.
    assert_eq!(composed.problem.inequality().len(), 4);
    let result = composed.solver.solve(&mut composed.problem, &start);
    assert_eq!(result.status, Status::Converged, "{result:?}");
    assert!(result.max_violation <= 1e-6, "{result:?}");
}

#[test]
fn mesh_scene_objects_are_seen_by_collision_distance() {
    let text = toy_problem(
        "",
        "    - {map: CollisionDistance, name: clear, params: {links: [link_4], objects: [crate], margin: 0.0}}\n",
    )
    .replace(
        "problem:\n",
        "scene:\n  - {name: crate, shape: {mesh: {file: meshes/box.obj, scale: [2, 2, 2]}}, pose: {position: [0.8, 0.0, 0.5]}}\nproblem:\n",
    );
    let mut composed = compose_text(&text).unwrap();
    let start = composed.problem.start().to_vec();
    composed.problem.evaluate(&start, false).unwrap();
    let phi = composed.problem.inequality()[0];
    assert!(phi.is_finite() && phi < 0.0, "clear at the start: {phi}");
}

#[test]
fn meshes_ignore_keeps_kinematics_only() {
    let text = toy_problem("  meshes: ignore\n", "    - {map: SelfCollision, params: {margin: 0.0}}\n");
    let e = compose_text(&text).err().unwrap();
    assert!(e.path == "problem.inequality[0].params" && e.message.contains("no pair"), "{e}");
    // The panda's meshes do not exist: ignored, it composes; loaded, the error names the link.
    let panda = "robot:\n  urdf: data/panda_with_meshes.urdf\n  meshes: ignore\n  start: [0, 0, 0, -1.5, 0, 1.5, 0]\nproblem:\n  type: BoundedEndPose\n  cost:\n    - {map: JointPose, params: {nominal: [0, 0, 0, 0, 0, 0, 0]}}\nsolver:\n  type: LevenbergMarquardt\n".replace("data/", "");
    assert!(compose_text(&panda).is_ok());
    let e = compose_text(&panda.replace("  meshes: ignore\n", "")).err().unwrap();
    assert_eq!(e.path, "robot.urdf");
    assert!(e.message.contains("link 'panda_link0'") && e.message.contains("searched"), "{e}");
}

#[test]
fn bad_mesh_configs_name_their_key() {
    let scene = |shape: &str| {
        toy_problem("", "    - {map: SelfCollision, params: {margin: 0.0}}\n")
            .replace("problem:\n", &format!("scene:\n  - {{name: thing, shape: {shape}}}\nproblem:\n"))
    };
    let e = compose_text(&scene("{mesh: {file: meshes/missing.stl}}")).err().unwrap();
    assert!(e.path == "scene[0].shape" && e.message.contains("missing.stl") && e.message.contains("searched"), "{e}");
    let e = compose_text(&scene("{mesh: {file: meshes/nan.obj}}")).err().unwrap();
    assert!(e.path == "scene[0].shape" && e.message.contains("not finite"), "{e}");
    let e = compose_text(&scene("{mesh: {file: meshes/box.obj, convex: round}}")).err().unwrap();
    assert!(e.message.contains("hull") && e.message.contains("decomposition"), "{e}");
    let e = compose_text(&toy_problem("  decompose: [elbow]\n", "    - {map: SelfCollision, params: {margin: 0.0}}\n"))
        .err()
        .unwrap();
    assert_eq!((e.path.as_str(), e.message.contains("elbow")), ("robot.decompose[0]", true), "{e}");
    let e = compose_text(&toy_problem("  srdf: nowhere.srdf\n", "    - {map: SelfCollision, params: {margin: 0.0}}\n"))
        .err()
        .unwrap();
    assert!(e.path == "robot.srdf" && e.message.contains("nowhere.srdf"), "{e}");
    let e = compose_text(&format!("{TOY_ARM}problem:\n  type: BoundedEndPose\n  cost: [{{map: JointPose, params: {{nominal: [0, 0, 0, 0]}}}}]\nsolver: {{type: LevenbergMarquardt}}\n").replace("package_paths: [vendor]", "package_paths: []")).err().unwrap();
    assert!(e.path == "robot.urdf" && e.message.contains("toy_arm_description"), "{e}");
}

#[test]
fn self_collision_keeps_the_folding_reach_clear() {
    let file = repo("configs/problems/lwr_self_collision_reach.yaml");
    let config = Config::from_file(&file).unwrap();
    let mut composed = compose(config.clone(), &file).and_then(oxotica_problems::Composed::end_pose).unwrap();
    let start = composed.problem.start().to_vec();
    let guarded = composed.solver.solve(&mut composed.problem, &start);
    assert_eq!(guarded.status, Status::Converged, "{guarded:?}");
    assert!(guarded.max_violation <= 1e-6, "{guarded:?}");
    // Without the constraint the same reach runs the arm into itself.
    let mut free = config.clone();
    free.problem.inequality.clear();
    let mut unguarded = compose(free, &file).and_then(oxotica_problems::Composed::end_pose).unwrap();
    let reckless = unguarded.solver.solve(&mut unguarded.problem, &start);
    composed.problem.evaluate(&reckless.x, false).unwrap();
    let worst = composed.problem.inequality().iter().copied().fold(f64::NEG_INFINITY, f64::max);
    assert!(worst > 0.01, "the free reach collides with itself: {worst}");
}
