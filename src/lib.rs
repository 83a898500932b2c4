#![doc = include_str!("../README.md")]
//!
//! ---
//!
//! oxotica: optimisation-based robot motion and shared autonomy, in the style of EXOTica.
//!
//! This facade is the one crate a user depends on: it re-exports the workspace's library
//! crates and nothing else (no command line, plots or experiments: those are `cli/` and
//! `experiments/`). Depending on it links every built-in plugin.

pub use nalgebra;
pub use oxotica_autonomy as autonomy;
pub use oxotica_core as model;
pub use oxotica_core::{
    Dynamics, DynamicsError, FrameId, FrameRequest, Kinematics, KinematicsError, MeshOptions, ModelError, Robot,
    RobotModel,
};
pub use oxotica_problems as problems;
pub use oxotica_solvers as solvers;
pub use oxotica_task_maps as task_maps;

pub use oxotica_autonomy::InputShaperPlugin;
pub use oxotica_core::plugin::{FromParams, Plugin};
pub use oxotica_core::{TaskMap, TaskMapPlugin};
pub use oxotica_solvers::SolverPlugin;

/// What a task-map plugin, a program composing problems, or a solver loop needs, in one line:
/// `use oxotica::prelude::*;`.
pub mod prelude {
    pub use nalgebra::DMatrixViewMut;
    pub use oxotica_core::inventory;
    pub use oxotica_core::{
        EvalContext, FrameId, FrameRequest, FromParams, Goal, GoalError, Kinematics, ParamError, Robot, RobotModel,
        Scene, TaskMap, TaskMapError, TaskMapPlugin,
    };
    pub use oxotica_problems::{Composed, ComposedProblem, EndPoseProblem, TaskProblem, TimeIndexedProblem};
    pub use oxotica_solvers::{Problem, SolveResult, Solver, Status};
}

/// For plugin authors: register with `oxotica::inventory::submit!` (same registry as the
/// built-in plugins, no extra dependency).
pub use oxotica_core::inventory;

/// The finite-difference Jacobian suite and a test environment for maps.
pub use oxotica_core::testing;

/// Every registered task map, sorted by name (the built-in ones included).
pub fn task_map_plugins() -> Vec<&'static TaskMapPlugin> {
    oxotica_task_maps::link();
    TaskMapPlugin::all()
}

/// The task map registered under `name`; the error lists the registered names.
pub fn task_map_plugin(name: &str) -> Result<&'static TaskMapPlugin, oxotica_core::ParamError> {
    oxotica_task_maps::link();
    TaskMapPlugin::find(name)
}

/// Every registered solver, sorted by name.
pub fn solver_plugins() -> Vec<&'static SolverPlugin> {
    SolverPlugin::all()
}

/// Every registered planner (the Sampling problem's solvers), sorted by name.
pub fn planner_plugins() -> Vec<&'static oxotica_solvers::PlannerPlugin> {
    oxotica_solvers::PlannerPlugin::all()
}

/// Every registered input shaper, sorted by name.
/// Every registered solver of shooting (dynamics) problems: FDDP, BoxFDDP, and any linked in.
pub fn shooting_solver_plugins() -> Vec<&'static oxotica_solvers::ShootingSolverPlugin> {
    oxotica_solvers::ShootingSolverPlugin::all()
}

pub fn input_shaper_plugins() -> Vec<&'static InputShaperPlugin> {
    InputShaperPlugin::all()
}

/// The bundled KUKA LWR 4 model (`configs/robots/kuka_lwr.urdf`), for commands and benchmarks
/// that need a robot without a file argument.
pub const KUKA_LWR_URDF: &str = include_str!("../configs/robots/kuka_lwr.urdf");

/// Tip frame of the bundled LWR.
pub const KUKA_LWR_FLANGE: &str = "lwr_flange";
