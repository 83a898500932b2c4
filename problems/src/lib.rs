//! oxotica-problems: the problem types (end-pose and time-indexed, sharing one
//! [`TaskStack`]), the YAML configuration, and composition of a problem and its solver from it.
//!
//! It owns the config format: YAML is read here and nowhere below (core, task maps and solvers
//! take typed parameters). It depends on core, the solvers and the built-in task maps (linked by
//! [`compose`]); it knows nothing of shared autonomy, experiments or the command line.

pub mod compose;
pub mod config;
pub mod end_pose;
pub mod goals;
pub mod jacobian_suite;
pub mod mpc;
pub mod problem_core;
pub mod robust_loss;
pub mod sampling;
mod schedule;
pub mod shooting;
pub mod task_stack;
pub mod time_indexed;
mod transition_rows;

pub use compose::{Composed, ComposedProblem, ComposedSampling, check_task, compose, load};
pub use config::{
    Config, ConfigError, EndPoseConfig, PluginConfig, ProblemKind, ProblemType, TimeIndexedConfig, VelocityLimits,
};
pub use end_pose::{EndPoseKind, EndPoseProblem};
pub use problem_core::{ProblemCore, TaskProblem};
pub use robust_loss::RobustLoss;
pub use sampling::{Contact, SamplingError, SamplingProblem};
pub use shooting::{DynamicShootingProblem, Integrator, ShootingSettings, StateBounds};
pub use task_stack::{ProblemError, Task, TaskId, TaskKind, TaskPass, TaskStack};
pub use time_indexed::{StepGoal, TimeIndexedKind, TimeIndexedProblem, TrajectorySettings};
