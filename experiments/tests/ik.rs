//! The IK benchmark's targets and runs: both solvers reach random reachable pose targets.

use std::path::{Path, PathBuf};

use oxotica_problems::config::Config;

fn repo(path: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..").join(path)
}

#[test]
fn both_solvers_reach_random_reachable_pose_targets() {
    let file = repo("configs/problems/lwr_reach.yaml");
    let base = Config::from_file(&file).unwrap();
    let goals = oxotica_experiments::ik::targets(&base, &file, 30, 17).unwrap();
    for (solver, required) in [("LevenbergMarquardt", 0.95), ("ClarabelSqp", 0.9)] {
        // The config's own LM settings (restarts) for LM; the SQP at its defaults.
        let config = base.clone().with_solver(solver);
        let run = oxotica_experiments::ik::run(&config, &file, &goals, 0, None).unwrap();
        assert!(run.success_rate >= required, "{solver}: {run:?}");
    }
}
