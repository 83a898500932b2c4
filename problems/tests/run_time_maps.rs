//! Task maps registered at run time are in the one registry: they compose from YAML like
//! built-in ones, are listed, and run in the registry's finite-difference suite; built-in names
//! are refused, and an unknown map's error lists them with the rest.

use std::path::Path;
use std::sync::Arc;

use oxotica_core::plugin::Plugin;
use oxotica_core::{Robot, TaskMapPlugin};
use oxotica_problems::TaskProblem;
use oxotica_problems::jacobian_suite::check_plugins;
use oxotica_problems::{Config, compose};

#[test]
fn a_run_time_map_composes_is_listed_and_is_checked_by_the_suite() {
    // A run-time map built through the same format-neutral deserializer: here, JointPose's.
    let posture = TaskMapPlugin::find("JointPose").expect("built in");
    let registered = TaskMapPlugin::register_at_run_time(
        "RuntimePosture",
        "JointPose registered at run time.",
        "{nominal: [0, 0.5, 0, -1, 0, 0.5, 0]}",
        Box::leak(Box::new(move |params: &mut dyn oxotica_core::plugin::erased_serde::Deserializer<'_>| {
            posture.build(params)
        })),
    )
    .unwrap();
    assert!(registered.is_run_time() && !posture.is_run_time());
    let no_build = || -> oxotica_core::plugin::RunTimeBuilder<dyn oxotica_core::TaskMap> {
        Box::leak(Box::new(|_: &mut dyn oxotica_core::plugin::erased_serde::Deserializer<'_>| unreachable!()))
    };
    let refused = TaskMapPlugin::register_at_run_time("EffPos", "", "{}", no_build()).err().unwrap();
    assert!(refused.contains("built-in task map"), "{refused}");
    assert!(TaskMapPlugin::register_at_run_time("bad name", "", "{}", no_build()).is_err());
    assert!(TaskMapPlugin::register_at_run_time("", "", "{}", no_build()).is_err());
    let listed = TaskMapPlugin::all();
    assert_eq!(listed.iter().filter(|p| p.name == "RuntimePosture").count(), 1);
    let lwr = concat!(env!("CARGO_MANIFEST_DIR"), "/../configs/robots/kuka_lwr.urdf");
    let robot = Arc::new(Robot::from_urdf_file(lwr).unwrap());
    let checks = check_plugins(&[registered], robot, 20, 7);
    assert!(checks[0].passed && checks[0].map == "RuntimePosture", "{:?}", checks[0]);
    let file = Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../configs/problems/inline-runtime.yaml"));
    let yaml = |params: &str| {
        format!(
            "robot: {{urdf: ../robots/kuka_lwr.urdf}}\nproblem:\n  type: BoundedEndPose\n  cost:\n    - {{map: RuntimePosture, name: posture, params: {params}}}\nsolver: {{type: LevenbergMarquardt}}\n"
        )
    };
    let composed = compose(Config::from_str(&yaml("{nominal: [0, 0.5, 0, -1, 0, 0.5, 0]}"), file).unwrap(), file)
        .and_then(oxotica_problems::Composed::end_pose)
        .unwrap();
    assert_eq!(composed.problem.tasks()[0].map_name(), "RuntimePosture");
    let bad = compose(Config::from_str(&yaml("{nominal: [0, 0.5]}"), file).unwrap(), file)
        .and_then(oxotica_problems::Composed::end_pose)
        .err()
        .unwrap();
    assert!(bad.path.starts_with("problem.cost[0].params"), "{bad}");
    let unknown = yaml("{}").replace("RuntimePosture", "Nope");
    let unknown = compose(Config::from_str(&unknown, file).unwrap(), file)
        .and_then(oxotica_problems::Composed::end_pose)
        .err()
        .unwrap();
    assert!(unknown.message.contains("RuntimePosture") && unknown.message.contains("EffPos"), "{unknown}");
}
