//! What the task-map tests share: the bundled LWR, finding a plugin, building one from YAML.

#![allow(dead_code)] // each test file uses its own part

use std::sync::Arc;

use oxotica_core::plugin::{Plugin, erased_serde};
use oxotica_core::{ParamError, Robot, TaskMap, TaskMapPlugin};

/// The bundled LWR.
pub fn lwr() -> Arc<Robot> {
    let urdf = format!("{}/../configs/robots/kuka_lwr.urdf", env!("CARGO_MANIFEST_DIR"));
    Arc::new(Robot::from_urdf_file(urdf).unwrap())
}

pub fn plugin(name: &str) -> &'static TaskMapPlugin {
    oxotica_task_maps::link(); // keep the registrations of the crate under test linked
    TaskMapPlugin::find(name).unwrap()
}

/// Builds `plugin` from a YAML parameter block.
pub fn build_yaml(plugin: &TaskMapPlugin, params: &str) -> Result<Box<dyn TaskMap>, ParamError> {
    let value: serde_yaml_ng::Value = serde_yaml_ng::from_str(params).unwrap();
    plugin.build(&mut <dyn erased_serde::Deserializer>::erase(&value))
}

/// Builds `plugin` from its own example parameters.
pub fn build_example(plugin: &TaskMapPlugin) -> Result<Box<dyn TaskMap>, ParamError> {
    match plugin.example() {
        oxotica_core::ExampleParams::Text(text) => build_yaml(plugin, text),
        oxotica_core::ExampleParams::Defaults(_) => panic!("task maps write their example out"),
    }
}
