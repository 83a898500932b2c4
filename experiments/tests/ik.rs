//! The IK benchmark's targets and runs: both solvers reach random reachable pose targets.

use std::path::{Path, PathBuf};

use oxotica_problems::TaskProblem;
use oxotica_problems::config::Config;

fn repo(path: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..").join(path)
}

#[test]
fn targets_are_poses_of_each_configs_reach_frame_and_lm_reaches_them() {
    // The Panda's tool-centre frame and the UR5's tool0 (with their wrist offsets), as the
    // configs name them: LM meets each random target within the success tolerances.
    for (config, required) in [("configs/problems/panda_reach.yaml", 0.95), ("configs/problems/ur5_reach.yaml", 0.9)] {
        let file = repo(config);
        let base = Config::from_file(&file).unwrap();
        assert!(oxotica_experiments::ik::reach_frame(&base).is_ok(), "{config}");
        let goals = oxotica_experiments::ik::targets(&base, &file, 30, 5).unwrap();
        let run = oxotica_experiments::ik::run(&base, &file, &goals, 0, None).unwrap();
        assert!(run.success_rate >= required, "{config}: {run:?}");
    }
    // A config without a `reach` task is refused, not guessed.
    let mut renamed = Config::from_file(&repo("configs/problems/lwr_reach.yaml")).unwrap();
    renamed.problem.cost[0].name = Some("grasp".into());
    let err = oxotica_experiments::ik::reach_frame(&renamed).unwrap_err();
    assert!(err.to_string().contains("'reach'"), "{err}");
}

#[test]
fn random_starts_are_states_within_the_limits_and_lm_reaches_the_targets_from_them() {
    let file = repo("configs/problems/lwr_reach.yaml");
    let base = Config::from_file(&file).unwrap();
    let mut goals = oxotica_experiments::ik::targets(&base, &file, 30, 8).unwrap();
    oxotica_experiments::ik::with_random_starts(&mut goals, &base, &file, 8).unwrap();
    let composed =
        oxotica_problems::compose(base.clone(), &file).and_then(oxotica_problems::Composed::end_pose).unwrap();
    let (lower, upper) = oxotica_solvers::Problem::bounds(&composed.problem);
    let config_start = composed.problem.start().to_vec();
    for goal in &goals {
        let start = goal.start.as_ref().expect("a start each");
        assert!(start.iter().zip(lower.iter().zip(upper)).all(|(x, (lo, hi))| lo <= x && x <= hi), "{start:?}");
        assert!(*start != config_start && *start != goal.state, "{start:?}");
    }
    let run = oxotica_experiments::ik::run(&base, &file, &goals, 0, None).unwrap();
    assert!(run.success_rate >= 0.95, "{run:?}");
}

#[test]
fn both_solvers_reach_random_reachable_pose_targets() {
    let file = repo("configs/problems/lwr_reach.yaml");
    let base = Config::from_file(&file).unwrap();
    let goals = oxotica_experiments::ik::targets(&base, &file, 30, 17).unwrap();
    for (solver, required) in [("LevenbergMarquardt", 0.95), ("Sqp", 0.9)] {
        // The config's own LM settings (restarts) for LM; the SQP at its defaults.
        let config = base.clone().with_solver(solver);
        let run = oxotica_experiments::ik::run(&config, &file, &goals, 0, None).unwrap();
        assert!(run.success_rate >= required, "{solver}: {run:?}");
    }
}

/// The bundled collision reach (EffPos + EffAxisAlign against a post and a ball, 12
/// CollisionDistance rows) with one Sqp setting changed: the result and its iterations.
fn collision_reach(key: &str, value: serde_yaml_ng::Value) -> oxotica_solvers::SolveResult {
    let file = repo("configs/problems/lwr_collision_reach.yaml");
    let mut config = Config::from_file(&file).unwrap();
    let serde_yaml_ng::Value::Mapping(params) = &mut config.solver.params else { panic!("params are a mapping") };
    params.insert(key.into(), value);
    let mut composed = oxotica_problems::compose(config, &file).and_then(oxotica_problems::Composed::end_pose).unwrap();
    let start = composed.problem.start().to_vec();
    composed.solver.solve(&mut composed.problem, &start)
}

#[test]
fn the_second_order_correction_stops_the_crawl_along_the_obstacles() {
    // Two collision rows end active; each Gauss–Newton step runs past their curved surfaces and
    // is cut by the merit (the Maratos effect). Corrected, the steps stay whole.
    let corrected = collision_reach("second_order_correction", true.into());
    let plain = collision_reach("second_order_correction", false.into());
    assert_eq!(corrected.status, oxotica_solvers::Status::Converged, "{corrected:?}");
    assert!(corrected.max_violation <= 1e-6 && corrected.cost <= plain.cost + 1e-9, "{corrected:?} vs {plain:?}");
    assert!(
        2 * corrected.iterations < plain.iterations,
        "{} iterations corrected, {} without",
        corrected.iterations,
        plain.iterations
    );
}

#[test]
fn both_qp_solvers_reach_the_same_constrained_optimum() {
    let dense = collision_reach("qp_solver", "dense".into());
    let clarabel = collision_reach("qp_solver", "clarabel".into());
    for result in [&dense, &clarabel] {
        assert_eq!(result.status, oxotica_solvers::Status::Converged, "{result:?}");
        assert!(result.max_violation <= 1e-6, "{result:?}");
    }
    assert!((dense.cost - clarabel.cost).abs() <= 1e-3 * clarabel.cost, "{dense:?} vs {clarabel:?}");
}
