//! `oxotica jacobians`: the finite-difference Jacobian suite over the task-map registry.

use std::sync::Arc;

use anyhow::Result;
use oxotica::Robot;
use oxotica::problems::jacobian_suite::{MapCheck, check_plugins};
use oxotica::testing::JACOBIAN_TOLERANCE;

#[derive(Debug, clap::Args)]
pub struct JacobiansArgs {
    /// Check only this map (a registered name).
    #[arg(long)]
    pub map: Option<String>,
    /// Random states per map.
    #[arg(long, default_value_t = 200, value_parser = crate::commands::count::<1, 1_000_000>)]
    pub samples: usize,
    /// Seed of the random states.
    #[arg(long, default_value_t = 2024)]
    pub seed: u64,
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
}

/// Runs the suite on the bundled LWR in the standard test environment.
pub fn check(args: &JacobiansArgs) -> Result<Vec<MapCheck>> {
    let plugins = match &args.map {
        Some(name) => vec![oxotica::task_map_plugin(name)?],
        None => oxotica::task_map_plugins(),
    };
    let robot = Arc::new(Robot::from_urdf_str(oxotica::KUKA_LWR_URDF)?);
    Ok(check_plugins(&plugins, robot, args.samples, args.seed))
}

/// The human-readable table.
pub fn table(checks: &[MapCheck]) -> String {
    let mut out = format!(
        "{:<20} {:>5} {:>12} {:>12} {:>8}  {}\n",
        "map", "rows", "max abs err", "max rel err", "skipped", "pass"
    );
    for c in checks {
        out += &format!(
            "{:<20} {:>5} {:>12.2e} {:>12.2e} {:>8}  {}\n",
            c.map,
            c.rows,
            c.max_abs_error,
            c.max_rel_error,
            format!("{}/{}", c.skipped, c.samples),
            if c.passed { "ok" } else { "FAIL" }
        );
        if let Some(f) = &c.failure {
            out += &format!("    {f}\n");
        }
    }
    let failed = checks.iter().filter(|c| !c.passed).count();
    out += &format!(
        "{} maps, {} passed, {} failed (tolerance |J - J_fd| <= {JACOBIAN_TOLERANCE:e} max(1, |J|))",
        checks.len(),
        checks.len() - failed,
        failed
    );
    out
}
