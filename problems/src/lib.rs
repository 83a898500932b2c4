//! oxotica-problems: problem types composed from YAML, solved by any registered solver.

pub mod compose;
pub mod config;
pub mod end_pose;
pub mod policy;
pub mod shapers;

pub use compose::{Composed, compose, load};
pub use config::{Config, ConfigError, ProblemType};
pub use end_pose::{EndPoseProblem, ProblemError, Task, TaskId, TaskKind};

/// Call (or reference) from a binary or test to keep this crate's registrations linked.
#[inline(never)]
pub fn link() {}
