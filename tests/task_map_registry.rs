//! The registry-wide finite-difference suite: every registered task map, built from its
//! example parameters on the bundled LWR, checked at 200 seeded random states.

use std::sync::Arc;

use oxotica::Robot;
use oxotica::testing::{JACOBIAN_TOLERANCE, check_jacobian};

const EXPECTED: [&str; 14] = [
    "AvoidLookAtSphere",
    "CollisionDistance",
    "Distance",
    "EffAxisAlign",
    "EffFrame",
    "EffOri",
    "EffPos",
    "GazeAt",
    "JointLimit",
    "JointPose",
    "LookAt",
    "MotionSmooth",
    "PointToPlane",
    "StandoffDist",
];

fn lwr() -> Arc<Robot> {
    Arc::new(Robot::from_urdf_str(oxotica::KUKA_LWR_URDF).unwrap())
}

#[test]
fn every_expected_map_is_registered_exactly_once() {
    let names: Vec<&str> = oxotica::task_map_plugins().iter().map(|p| p.name).collect();
    for expected in EXPECTED {
        assert_eq!(names.iter().filter(|&&n| n == expected).count(), 1, "{expected} in {names:?}");
    }
}

#[test]
fn every_registered_map_matches_finite_differences() {
    let mut failures = Vec::new();
    for plugin in oxotica::task_map_plugins() {
        let mut map = plugin.build_example().unwrap_or_else(|e| panic!("{}: example params: {e}", plugin.name));
        let report = check_jacobian(map.as_mut(), lwr(), 200, 2024).unwrap_or_else(|e| panic!("{}: setup: {e}", plugin.name));
        println!(
            "{:<18} rows {:>3}  max abs {:.2e}  max rel {:.2e}  skipped {}",
            plugin.name, report.rows, report.max_abs_error, report.max_rel_error, report.skipped
        );
        assert!(report.rows > 0, "{} produced no rows", plugin.name);
        if !report.passed() {
            failures.push(format!("{}: {report:?}", plugin.name));
        }
    }
    assert!(failures.is_empty(), "tolerance {JACOBIAN_TOLERANCE}:\n{}", failures.join("\n"));
}
