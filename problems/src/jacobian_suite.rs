//! The finite-difference Jacobian suite over the task-map registry: every map built from its
//! own example parameters and checked against central differences at seeded random states
//! (`oxotica jacobians`, Python's `check_jacobians`).

use std::sync::Arc;

use oxotica_core::testing::{JACOBIAN_TOLERANCE, check_jacobian};
use oxotica_core::{Robot, TaskMapPlugin};
use serde::Serialize;

use crate::config::build_example;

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

/// Runs the suite for `plugins` on `robot` in the standard test environment.
pub fn check_plugins(
    plugins: &[&'static TaskMapPlugin],
    robot: Arc<Robot>,
    samples: usize,
    seed: u64,
) -> Vec<MapCheck> {
    let mut checks = Vec::with_capacity(plugins.len());
    for &plugin in plugins {
        let failed = |failure: String| MapCheck {
            map: plugin.name.to_string(),
            rows: 0,
            samples,
            skipped: 0,
            max_abs_error: f64::NAN,
            max_rel_error: f64::NAN,
            passed: false,
            failure: Some(failure),
        };
        let mut map = match build_example(plugin) {
            Ok(map) => map,
            Err(e) => {
                checks.push(failed(format!("example params: {e}")));
                continue;
            }
        };
        let report = match check_jacobian(map.as_mut(), robot.clone(), samples, seed) {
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
    checks
}
