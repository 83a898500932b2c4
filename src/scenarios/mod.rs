//! The paper's experiments as scenarios.

pub mod spray;
