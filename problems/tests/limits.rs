//! The stated size limits: a chain of more joints than the dense solvers take is refused at
//! composition, naming the solver and the limit; a problem whose rows x joints pass the dense
//! Jacobian limit is refused at evaluation; chains within the limits still solve.

use std::path::PathBuf;

use oxotica_problems::TaskProblem;
use oxotica_problems::{Composed, Config, compose};
use oxotica_solvers::{EvaluationError, MAX_DENSE_ENTRIES, MAX_DENSE_VARIABLES, Problem, Status};

/// A serial chain of `joints` revolute joints (alternating axes), 1 cm apart.
fn chain_urdf(joints: usize) -> String {
    let mut text = String::from("<robot name=\"chain\">\n<link name=\"l0\"/>\n");
    for j in 0..joints {
        let axis = if j % 2 == 0 { "0 0 1" } else { "0 1 0" };
        text += &format!(
            "<link name=\"l{}\"/><joint name=\"j{j}\" type=\"revolute\"><parent link=\"l{j}\"/><child link=\"l{}\"/><origin xyz=\"0 0 0.01\"/><axis xyz=\"{axis}\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n",
            j + 1,
            j + 1
        );
    }
    text + "</robot>\n"
}

/// A config reaching with the chain's tip, the URDF written beside it in a temporary folder.
fn chain_config(joints: usize, extra: &str) -> (PathBuf, Config) {
    let dir = std::env::temp_dir().join(format!("oxotica-limits-{}-{joints}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("chain.urdf"), chain_urdf(joints)).unwrap();
    let file = dir.join("problem.yaml");
    let text = format!(
        "robot: {{urdf: chain.urdf}}\nproblem:\n  type: {}\n  cost:\n    - {{map: EffPos, name: reach, goal: [0.1, 0.1, {}], params: {{frame: l{joints}}}}}\n{extra}solver: {{type: {}}}\n",
        if extra.is_empty() { "BoundedEndPose" } else { "EndPose" },
        0.008 * joints as f64,
        if extra.is_empty() { "LevenbergMarquardt" } else { "Sqp" },
    );
    let config = Config::from_str(&text, &file).unwrap();
    (file, config)
}

#[test]
fn a_chain_past_the_dense_limit_is_refused_naming_the_limit() {
    let (file, config) = chain_config(MAX_DENSE_VARIABLES + 1, "");
    let error = compose(config, &file).and_then(Composed::end_pose).err().expect("refused");
    assert_eq!(error.path, "solver.type");
    assert!(error.message.contains(&format!("{} joints", MAX_DENSE_VARIABLES + 1)), "{error}");
    assert!(error.message.contains(&format!("at most {MAX_DENSE_VARIABLES}")), "{error}");
    std::fs::remove_dir_all(file.parent().unwrap()).ok();
}

#[test]
fn a_long_chain_within_the_limit_solves() {
    let (file, config) = chain_config(200, "");
    let mut composed = compose(config, &file).and_then(Composed::end_pose).expect("composes");
    let start = composed.problem.start().to_vec();
    let result = composed.solver.solve(&mut composed.problem, &start);
    assert_eq!(result.status, Status::Converged, "{}", result.reason);
    std::fs::remove_dir_all(file.parent().unwrap()).ok();
}

#[test]
fn rows_times_joints_past_the_dense_limit_is_an_evaluation_error() {
    // 1000 joints, and sphere rows to pass the limit: one row per history point.
    let joints = 1000;
    let points = MAX_DENSE_ENTRIES / joints + 1;
    let (file, mut config) = chain_config(
        joints,
        &format!("  inequality:\n    - {{map: AvoidLookAtSphere, params: {{frame: l{joints}, radius: 0.01}}}}\n"),
    );
    config.problem.history = (0..points).map(|i| [1.0 + i as f64 * 1e-6, 0.0, 0.0]).collect();
    let mut composed = compose(config, &file).and_then(Composed::end_pose).expect("composes");
    let start = composed.problem.start().to_vec();
    let error = composed.problem.evaluate(&start, true).expect_err("too large");
    assert_eq!(error, EvaluationError::TooLarge { rows: points + 3, dof: joints });
    assert!(error.to_string().contains(&MAX_DENSE_ENTRIES.to_string()), "{error}");
    std::fs::remove_dir_all(file.parent().unwrap()).ok();
}
