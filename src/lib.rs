#![doc = include_str!("../README.md")]
//!
//! ---
//!
//! oxotica: optimisation-based robot motion and shared autonomy, in the style of EXOTica.
//!
//! This facade re-exports the workspace crates and holds the command implementations behind
//! the `oxotica` CLI. It also references every plugin crate so that their `inventory`
//! registrations are linked into any binary that uses oxotica.

pub use oxotica_core as model;
pub use oxotica_core::{FrameId, FrameRequest, Kinematics, KinematicsError, ModelError, Robot, RobotModel};
pub use oxotica_problems as problems;
pub use oxotica_solvers as solvers;
pub use oxotica_task_maps as task_maps;

pub mod commands;
#[cfg(feature = "gamepad")]
pub mod gamepad;
pub mod plots;
pub mod scenarios;

/// For plugin authors: register with `oxotica::inventory::submit!` (same registry as the
/// built-in plugins, no extra dependency).
pub use oxotica_core::inventory;

/// The finite-difference Jacobian suite and a test environment for maps.
pub use oxotica_core::testing;

/// Every registered solver, sorted by name.
pub fn solver_plugins() -> Vec<&'static oxotica_solvers::SolverPlugin> {
    oxotica_solvers::link();
    oxotica_solvers::solver_plugins()
}

/// Every registered task map, sorted by name (the plugin crates are linked by this facade).
pub fn task_map_plugins() -> Vec<&'static oxotica_core::TaskMapPlugin> {
    link_plugins();
    oxotica_core::task_map::task_map_plugins()
}

/// The task map registered under `name`; the error lists the registered names.
pub fn task_map_plugin(name: &str) -> Result<&'static oxotica_core::TaskMapPlugin, oxotica_core::ParamError> {
    link_plugins();
    oxotica_core::task_map::task_map_plugin(name)
}

/// The bundled KUKA LWR 4 model (`configs/robots/kuka_lwr.urdf`), for commands and benchmarks
/// that need a robot without a file argument.
pub const KUKA_LWR_URDF: &str = include_str!("../configs/robots/kuka_lwr.urdf");

/// Tip frame of the bundled LWR.
pub const KUKA_LWR_FLANGE: &str = "lwr_flange";

/// Keeps every plugin crate's registrations in the binary (the linker drops crates nothing
/// references, and their `inventory` entries with them).
pub fn link_plugins() {
    oxotica_task_maps::link();
    oxotica_solvers::link();
    oxotica_problems::link();
}

/// Every registered input shaper, sorted by name.
pub fn input_shaper_plugins() -> Vec<&'static oxotica_core::InputShaperPlugin> {
    link_plugins();
    oxotica_core::input_shaper::input_shaper_plugins()
}
