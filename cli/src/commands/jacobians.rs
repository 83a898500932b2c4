//! `oxotica jacobians`: the finite-difference Jacobian suite over the task-map registry.

use std::sync::Arc;

use anyhow::Result;
use serde::Serialize;

use oxotica::Robot;
use oxotica::testing::{JACOBIAN_TOLERANCE, check_jacobian};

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

/// One map's line of the suite.
#[derive(Debug, Serialize)]
pub struct MapCheck {
    pub map: String,
    pub rows: usize,
    pub samples: usize,
    pub skipped: usize,
    pub max_abs_error: f64,
    pub max_rel_error: f64,
    pub passed: bool,
    /// Why it failed, when it did.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub failure: Option<String>,
}

/// Runs the suite on the bundled LWR in the standard test environment.
pub fn check(args: &JacobiansArgs) -> Result<Vec<MapCheck>> {
    let plugins = match &args.map {
        Some(name) => vec![oxotica::task_map_plugin(name)?],
        None => oxotica::task_map_plugins(),
    };
    let robot = Arc::new(Robot::from_urdf_str(oxotica::KUKA_LWR_URDF)?);
    let mut checks = Vec::with_capacity(plugins.len());
    for plugin in plugins {
        let failed = |failure: String| MapCheck {
            map: plugin.name.to_string(),
            rows: 0,
            samples: args.samples,
            skipped: 0,
            max_abs_error: f64::NAN,
            max_rel_error: f64::NAN,
            passed: false,
            failure: Some(failure),
        };
        let mut map = match oxotica::problems::config::build_example(plugin) {
            Ok(map) => map,
            Err(e) => {
                checks.push(failed(format!("example params: {e}")));
                continue;
            }
        };
        let report = match check_jacobian(map.as_mut(), robot.clone(), args.samples, args.seed) {
            Ok(report) => report,
            Err(e) => {
                checks.push(failed(format!("setup: {e}")));
                continue;
            }
        };
        let passed = report.passed();
        let failure = (!passed).then(|| match (&report.inconsistencies.first(), &report.worst) {
            (Some(problem), _) => problem.to_string(),
            (None, Some(w)) if report.max_rel_error > JACOBIAN_TOLERANCE => format!(
                "J[{}, {}] = {:e}, finite differences {:e}, at x = {:?}",
                w.row, w.column, w.analytic, w.numeric, w.state
            ),
            _ => format!("{} of {} states skipped as non-differentiable", report.skipped, report.samples),
        });
        checks.push(MapCheck {
            map: plugin.name.to_string(),
            rows: report.rows,
            samples: report.samples,
            skipped: report.skipped,
            max_abs_error: report.max_abs_error,
            max_rel_error: report.max_rel_error,
            passed,
            failure,
        });
    }
    Ok(checks)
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
