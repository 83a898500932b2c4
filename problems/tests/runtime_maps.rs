//! Task maps registered at run time compose from YAML like built-in ones; built-in names are
//! refused, and an unknown map's error lists the run-time maps.

use std::path::Path;
use std::sync::Arc;

use oxotica_core::TaskMapPlugin;
use oxotica_problems::TaskProblem;
use oxotica_problems::config::build_plugin;
use oxotica_problems::{Config, compose, runtime_maps};

#[test]
fn a_run_time_map_composes_and_its_errors_name_the_key() {
    runtime_maps::register(
        "RuntimePosture",
        Arc::new(|params| build_plugin(TaskMapPlugin::find("JointPose").expect("built in"), params)),
    )
    .unwrap();
    assert!(runtime_maps::register("EffPos", Arc::new(|_| unreachable!())).unwrap_err().contains("built-in"));
    assert!(runtime_maps::register("bad name", Arc::new(|_| unreachable!())).is_err());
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
    assert!(unknown.message.contains("run-time maps: RuntimePosture"), "{unknown}");
}
