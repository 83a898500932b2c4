//! The paper's experiments as scenarios.

pub mod grasp;
pub mod spray;
