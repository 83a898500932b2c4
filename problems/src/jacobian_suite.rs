//! The finite-difference Jacobian suite over the task-map registry: every map built from its
//! own example parameters and checked against central differences at seeded random states
//! (`oxotica jacobians`, Python's `check_jacobians`).

use std::sync::Arc;

use oxotica_core::testing::{JACOBIAN_TOLERANCE, check_jacobian};
use oxotica_core::{Robot, TaskMap, TaskMapPlugin};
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
    /// The entry of largest relative error: `(row, column, analytic, finite differences)`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub worst: Option<(usize, usize, f64, f64)>,
    /// Why it failed, when it did.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub failure: Option<String>,
}

impl MapCheck {
    fn failed(map: &str, samples: usize, failure: String) -> Self {
        MapCheck {
            map: map.to_string(),
            rows: 0,
            samples,
            skipped: 0,
            max_abs_error: f64::NAN,
            max_rel_error: f64::NAN,
            passed: false,
            worst: None,
            failure: Some(failure),
        }
    }
}

/// Runs the suite for `plugins` (each built from its example parameters) on `robot` in the
/// standard test environment.
pub fn check_plugins(
    plugins: &[&'static TaskMapPlugin],
    robot: Arc<Robot>,
    samples: usize,
    seed: u64,
) -> Vec<MapCheck> {
    plugins
        .iter()
        .map(|&plugin| match build_example(plugin) {
            Ok(mut map) => check_map(plugin.name, map.as_mut(), robot.clone(), samples, seed),
            Err(e) => MapCheck::failed(plugin.name, samples, format!("example params: {e}")),
        })
        .collect()
}

/// Runs the suite on one map instance (named `name` in the line) on `robot`.
pub fn check_map(name: &str, map: &mut dyn TaskMap, robot: Arc<Robot>, samples: usize, seed: u64) -> MapCheck {
    let report = match check_jacobian(map, robot, samples, seed) {
        Ok(report) => report,
        Err(e) => return MapCheck::failed(name, samples, format!("setup: {e}")),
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
    MapCheck {
        map: name.to_string(),
        rows: report.rows,
        samples: report.samples,
        skipped: report.skipped,
        max_abs_error: report.max_abs_error,
        max_rel_error: report.max_rel_error,
        passed,
        worst: report.worst.as_ref().map(|w| (w.row, w.column, w.analytic, w.numeric)),
        failure,
    }
}
